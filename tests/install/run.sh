#!/bin/sh
# The installed package, as a user gets it: sightline installed to a
# temporary prefix, the build tree moved away (nothing may be found there),
# the examples (a CMake project of their own, find_package(sightline)) built
# against the prefix and run, each checked to write its output; then the
# installed program draws and renders. Needs the release build.
set -eu
cd "$(dirname "$0")/../.."
root=$(pwd)
work=$(mktemp -d)
prefix="$work/prefix"
cmake --preset release -DCMAKE_INSTALL_PREFIX="$prefix" > "$work/configure.log"
cmake --build --preset release > "$work/build.log"
cmake --install build/release > "$work/install.log"
mv build/release build/release.away
restore() { if [ -d "$root/build/release.away" ]; then mv "$root/build/release.away" "$root/build/release"; fi; }
trap restore EXIT
cmake -S examples -B "$work/examples" -DCMAKE_PREFIX_PATH="$prefix" > "$work/examples.log"
cmake --build "$work/examples"
mkdir -p "$work/run"
cd "$work/run"
"$work/examples/teapot_hidden_lines"
"$work/examples/scene_in_code"
"$work/examples/terrain"
"$prefix/bin/sightline" hlr --teapot -o installed.svg
"$prefix/bin/sightline" render --teapot -o installed.png
for f in teapot.svg scene.svg scene.png terrain.png installed.svg installed.png; do
  [ -s "$f" ] || { echo "install test: $f was not written"; exit 1; }
done
grep -q 'id="layer-pen-1"' scene.svg || { echo "install test: scene.svg has no pen layers"; exit 1; }
echo "install test: the examples built against $prefix and ran: $(ls | tr '\n' ' ')"
