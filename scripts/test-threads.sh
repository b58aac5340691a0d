#!/usr/bin/env bash
# The tests labelled "threads" under ThreadSanitizer (the tsan preset, build/tsan): the parallel
# runner, 1,000 localizers and C API handles with worker threads, floor-localize evaluate's walk
# workers, and the Wi-Fi component's TBB loops (predictions, residual kriging, the fit's progress
# and stop). Only their targets are built: the runtime and libfloor's Wi-Fi component, no CGAL.
# Their bundle is written by the mapcompiler of an earlier, uninstrumented build.
# Usage: scripts/test-threads.sh [mapcompiler] [--with-build]
#   mapcompiler   default build/default/bin/mapcompiler (scripts/test.sh has just built it)
#   --with-build  also the label "threads-build": the map build on a worker thread, stopped from
#                 the thread that started it, as the editor runs it (all of libfloor instrumented:
#                 too long for CI)
set -euo pipefail
cd "$(dirname "$0")/.."
mapcompiler="$PWD/build/default/bin/mapcompiler"
with_build=0
for arg in "$@"; do
  case "$arg" in
    --with-build) with_build=1 ;;
    *) mapcompiler="$(realpath "$arg")" ;;
  esac
done
if [ ! -x "$mapcompiler" ]; then
  echo "test-threads.sh: $mapcompiler is not built (scripts/test.sh or cmake --build --preset default first)" >&2
  exit 2
fi

targets=(test_runtime_threads test_wifi_parallel floor_localize)
labels="^threads$"
if [ "$with_build" = 1 ]; then
  targets+=(test_map_build_worker)
  labels="^threads(-build)?$"
fi
cmake --preset tsan -DFLOOR_TEST_MAPCOMPILER="$mapcompiler" >/dev/null
cmake --build build/tsan --target "${targets[@]}" -j "$(nproc)"
ctest --preset tsan -L "$labels" -j "$(nproc)"
