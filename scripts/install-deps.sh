#!/usr/bin/env bash
# Installs the Debian 12 packages this project builds, tests and benchmarks with.
# Run as root on a fresh Debian 12 machine. Safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  # quicker rebuilds, used by CMake when present (cmake/FloorBuildSpeed.cmake)
  ccache mold
  # libfloor / mapcompiler
  libcgal-dev libgmp-dev libmpfr-dev libassimp-dev libeigen3-dev
  nlohmann-json3-dev libcli11-dev libtbb-dev
  # projected GeoJSON (EPSG codes) in the GeoJSON importer
  libproj-dev
  # OSM indoor (.osm XML, .osm.pbf) in the OSM importer: libosmium and what it reads with
  libosmium2-dev libprotozero-dev libexpat1-dev zlib1g-dev libbz2-dev
  # IndoorGML 1.0 in the IndoorGML importer
  libpugixml-dev
  # DXF (architects' CAD plans) in the DXF importer; GPL-2.0-or-later, libfloor only
  libdxflib-dev
  # UUIDv5 ids in the IMDF export (util-linux libuuid: uuid_generate_sha1)
  uuid-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  # the runtime and its tests for 32-bit x86 (preset runtime-m32); qemu-user runs them where the
  # kernel does not run 32-bit programs
  g++-multilib qemu-user
  # the Python module libfloor_rt, its tests and examples/evaluate.py
  python3-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
  # the runtime compiled to WebAssembly (web/: the browser viewer) and the headless browser its
  # test opens the viewer in; Debian's emscripten ships its system libraries prebuilt
  emscripten chromium
  # bench_routing_vs_detour only (zlib licence; never linked into the runtime)
  librecast-dev
  # editor (Qt 6) and its screenshots
  qt6-base-dev qt6-base-dev-tools qt6-pdf-dev libqt6opengl6-dev libgl-dev
  xvfb xauth
  # schema conformance tests, the fuzzer (clang's libFuzzer)
  python3 python3-jsonschema clang libclang-rt-14-dev
)

export DEBIAN_FRONTEND=noninteractive
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps.sh: run as root (it calls apt-get install)" >&2
  exit 3
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# Node.js and npm run the Khronos glTF validator in the tests. Machines that already carry a
# Node.js with its own npm (e.g. from NodeSource) keep it: Debian's npm conflicts with that.
if ! command -v npm >/dev/null 2>&1; then
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends nodejs npm
fi
echo "install-deps.sh: all ${#packages[@]} packages present"
