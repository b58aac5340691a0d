#!/usr/bin/env bash
# The tests labelled "threads" under ThreadSanitizer (the tsan preset, build/tsan): the parallel
# runner on its own, 1,000 localizers and 1,000 C API handles with worker threads created, run
# and destroyed, and libfloor's Wi-Fi loops (test_wifi_parallel: predictions, the interpolation
# error, the residual kriging, the fit's progress and stop). Only their targets are built: the
# runtime and its tools, and of libfloor the Wi-Fi component and what it links (model, io), no
# CGAL. Their bundle is written by the mapcompiler of an earlier, uninstrumented build.
# The Wi-Fi loops run on std::thread under TSan (FLOOR_PARALLEL_STD_THREADS, set by the preset;
# libfloor/src/wifi/parallel_for.hpp), not on TBB as elsewhere: Debian's libtbb is not
# instrumented, so TSan would not see TBB hand work to its threads and back and would report
# every parallel_for. Each loop body writes only its own indices, so both give the same bits.
# The tsan test preset leaves out test_wifi_parallel's five residual-kriging tests on the default
# 99-candidate grid (minutes under TSan); its 2 x 2 grid test scores candidates in parallel.
# What does not run under TSan: the map build on a worker thread (test_map_build_worker), which
# links the CGAL-heavy bundle and nav components, and the editor's build worker: Qt is not
# instrumented either (the preset builds no editor). Both run uninstrumented in the default build.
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
cmake --build build/tsan --target test_runtime_threads test_wifi_parallel -j "$(nproc)"
ctest --preset tsan -L '^threads$' -j "$(nproc)"
