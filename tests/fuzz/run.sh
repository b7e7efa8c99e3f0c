#!/bin/sh
# Runs every fuzz target for SECONDS (default 30) on a copy of its seed corpus,
# with its dictionary; a crash, leak, timeout or out-of-memory fails the run
# and leaves the input in build/fuzz/artifacts/. Usage: tests/fuzz/run.sh [SECONDS]
set -eu
cd "$(dirname "$0")/../.."
seconds=${1:-30}
bin=build/fuzz/tests/fuzz
mkdir -p build/fuzz/artifacts
status=0
for reader in obj off ply stl bpt curve_json surface_json; do
  work=build/fuzz/work/$reader
  mkdir -p "$work"
  echo "fuzz_$reader: ${seconds}s"
  if ! "$bin/fuzz_$reader" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -dict="tests/fuzz/dict/$reader.dict" -print_final_stats=1 \
      -artifact_prefix="build/fuzz/artifacts/$reader-" "$work" "tests/fuzz/corpus/$reader" \
      > "build/fuzz/$reader.log" 2>&1; then
    echo "fuzz_$reader FAILED; see build/fuzz/$reader.log"
    tail -n 40 "build/fuzz/$reader.log"
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "build/fuzz/$reader.log" || true
  grep -E "#[0-9]+.*(pulse|REDUCE|NEW)" "build/fuzz/$reader.log" | tail -n 1 || true
done
exit $status
