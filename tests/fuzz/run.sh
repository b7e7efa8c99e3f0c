#!/bin/sh
# Runs every fuzz target on a fresh copy of its seed corpus, with its
# dictionary: a fixed seed and a fixed number of executions (about 30 s each
# here), capped at SECONDS (default 45), so a run is reproducible. A crash,
# leak, timeout or out-of-memory fails the run and leaves the input in
# build/fuzz/artifacts/. Usage: tests/fuzz/run.sh [SECONDS] [RUN_SCALE]
# (RUN_SCALE multiplies the executions; 0 runs until SECONDS alone).
set -eu
cd "$(dirname "$0")/../.."
seconds=${1:-45}
scale=${2:-1}
bin=build/fuzz/tests/fuzz
mkdir -p build/fuzz/artifacts
# Leaks inside the system libraries (fontconfig, OpenImageIO) are listed there.
export LSAN_OPTIONS="suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
for entry in obj:400000 off:600000 ply:800000 stl:600000 bpt:100000 curve_json:500000 \
             surface_json:500000 scene_json:100000 gltf:100000 png:200000 exr:100000 tiff:100000; do
  reader=${entry%%:*}
  runs=$(( ${entry#*:} * scale ))
  [ "$scale" -eq 0 ] && runs=-1
  work=build/fuzz/work/$reader
  rm -rf "$work"
  mkdir -p "$work"
  log=build/fuzz/$reader.log
  if "$bin/fuzz_$reader" -seed=1 -runs="$runs" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=65536 -dict="tests/fuzz/dict/$reader.dict" \
      -print_final_stats=1 -artifact_prefix="build/fuzz/artifacts/$reader-" \
      "$work" "tests/fuzz/corpus/$reader" > "$log" 2>&1; then
    echo "fuzz_$reader: $(grep -E '^#[0-9]+' "$log" | tail -n 1 | cut -c1-90)"
  else
    echo "fuzz_$reader FAILED; see $log"
    tail -n 40 "$log"
    status=1
  fi
done
exit $status
