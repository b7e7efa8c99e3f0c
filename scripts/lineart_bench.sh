#!/bin/sh
# sightline's feature lines against Blender's Line Art (the peer of issue 19)
# on the same 2.1M-triangle fBm terrain, 1024 x 1024, perspective, whole
# process and Line Art's calculation alone. Needs Debian's blender (installed
# here if missing) and a release build. Usage: scripts/lineart_bench.sh [RUNS]
set -eu
cd "$(dirname "$0")/.."
runs=${1:-3}
if ! command -v blender > /dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q blender > /dev/null
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sightline=build/release/apps/sightline
"$sightline" fractal terrain --method noise --size 1025 --ascii -o "$work/terrain.ply" --quiet 2> /dev/null
view="2,-3,1.6 0,0,0 35"
for run in $(seq "$runs"); do
  /usr/bin/time -f "sightline run $run: %e s whole process, %M KB" \
    "$sightline" hlr "$work/terrain.ply" --eye 2,-3,1.6 --target 0,0,0 --fov 35 --size 1024x1024 \
    -o "$work/terrain.svg" --quiet 2>&1 | grep -v "^sightline hlr:"
  /usr/bin/time -f "blender run $run: %e s whole process, %M KB" \
    blender -b -P scripts/lineart.py -- "$work/terrain.ply" 1024 $view 2>&1 | grep -E "^lineart|run"
done
