#!/bin/sh
# The whole demo, timed: `sightline demo` into a temporary folder, then the
# seconds of each picture's command (from demo_times.tsv), slowest first.
# Usage: scripts/demo_bench.sh [path/to/sightline]   (default: the release build)
set -eu
sightline="${1:-$(dirname "$0")/../build/release/apps/sightline}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
start=$(date +%s.%N)
"$sightline" demo --quiet --out "$out" 2>/dev/null
end=$(date +%s.%N)
echo "demo: $(echo "$end - $start" | bc) s in all; each picture's command:"
sort -rn "$out/demo_times.tsv" | awk -F'\t' '{ printf "  %7.2f s  %s\n", $1, $2 }'
