#!/bin/sh
# Installs every Debian 12 package sightline needs to build, test and run.
# Idempotent: installs only what is missing. Run as root or through sudo.
# With --tests, also the packages only the tests use as references (headless
# Chromium, which loads the demo's gallery page; GDAL's gdaldem, for hillshade).
# (libosmesa6-dev and libembree-dev are the peers of the hidden-surface
# benchmarks, sightline_peers_bench; nothing else links them.)
set -eu

packages="
  build-essential cmake ninja-build pkg-config git
  clang clang-format libclang-rt-14-dev
  libopenmesh-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libglm-dev libopenimageio-dev openimageio-tools
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libtinygltf-dev libtbb-dev libcairo2-dev
  librsvg2-bin
  libosmesa6-dev libembree-dev
"
if [ "${1:-}" = "--tests" ]; then
  packages="$packages chromium gdal-bin"
fi

missing=""
for p in $packages; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "setup: all packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  sudo=""
else
  sudo="sudo"
fi

echo "setup: installing$missing"
$sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
# shellcheck disable=SC2086
$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing
