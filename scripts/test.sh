#!/usr/bin/env bash
# Builds everything and runs every test: the README's second command, and what CI runs. After the
# default build, the tests labelled "threads" once more under ThreadSanitizer (scripts/test-threads.sh).
# Usage: scripts/test.sh [preset]   (default: "default"; "asan" for the sanitizer build)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-default}"

bash scripts/install-deps.sh
cmake --preset "$preset"
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" -j "$(nproc)"
if [ "$preset" = default ]; then
  scripts/test-threads.sh build/default/bin/mapcompiler
fi
