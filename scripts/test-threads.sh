#!/usr/bin/env bash
# The tests labelled "threads" under ThreadSanitizer (the tsan preset, build/tsan): the parallel
# runner on its own, and 1,000 localizers and 1,000 C API handles with worker threads created,
# run and destroyed. Only their targets are built (the runtime and its tools, no libfloor); their
# bundle is written by the mapcompiler of an earlier, uninstrumented build.
# What does not run under TSan: libfloor's TBB loops (Wi-Fi predictions, residual kriging, the
# fit's progress and stop: test_wifi_parallel) and the map build on a worker thread
# (test_map_build_worker), whose fit runs on TBB. Debian's libtbb is not instrumented, so TSan
# does not see TBB hand work to its threads and back, and reports every parallel_for, inside TBB's
# headers and in the loop bodies alike. Both tests run uninstrumented in the default build.
# Usage: scripts/test-threads.sh [mapcompiler]
#   mapcompiler   default build/default/bin/mapcompiler (scripts/test.sh has just built it)
set -euo pipefail
cd "$(dirname "$0")/.."
mapcompiler="$(realpath "${1:-build/default/bin/mapcompiler}")"
if [ ! -x "$mapcompiler" ]; then
  echo "test-threads.sh: $mapcompiler is not built (scripts/test.sh or cmake --build --preset default first)" >&2
  exit 2
fi
cmake --preset tsan -DFLOOR_TEST_MAPCOMPILER="$mapcompiler" >/dev/null
cmake --build build/tsan --target test_runtime_threads -j "$(nproc)"
ctest --preset tsan -L '^threads$' -j "$(nproc)"
