#!/usr/bin/env bash
# Builds everything and runs every test: the README's second command, and what CI runs. The
# default build includes the runtime in WebAssembly when Emscripten is installed (web/CMakeLists.txt),
# which ctest's web.viewer_replay opens in headless Chromium. After the default build, the
# runtime alone for 32-bit x86, and the tests labelled "threads" once more under
# ThreadSanitizer (scripts/test-threads.sh).
# Usage: scripts/test.sh [preset]   (default: "default"; "asan" for the sanitizer build)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-default}"

bash scripts/install-deps.sh
cmake --preset "$preset"
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" -j "$(nproc)"

# The runtime alone for 32-bit x86 (g++ -m32) and its tests, on bundles compiled by the
# mapcompiler just built: catches size and alignment assumptions of 64-bit machines.
if [ "$preset" = default ]; then
  cmake --preset runtime-m32
  cmake --build --preset runtime-m32 -j "$(nproc)"
  ctest --preset runtime-m32 -j "$(nproc)"
  scripts/test-threads.sh build/default/bin/mapcompiler
fi
