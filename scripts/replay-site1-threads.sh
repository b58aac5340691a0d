#!/usr/bin/env bash
# The threaded part of test_runtime_localizer_real (LocalizerRealData) over and over, for a
# sanitizer build of floor-localize: each of ILC site 1's 40 test walks replayed by its own
# `floor-localize replay --threads 2` (a localizer with two worker threads, started and stopped
# once per walk, as the test does), for ROUNDS rounds. Any exit other than 0 (a crash, a
# ThreadSanitizer report: exit 66, an AddressSanitizer report: exit 1) stops it with the walk's
# output. The bundle is the one scripts/evaluate-site1.sh writes (build/site1/site1.floorbundle,
# the test's bundle made by mapcompiler from the training walks).
# Usage: scripts/replay-site1-threads.sh FLOOR_LOCALIZE [ROUNDS]   (ROUNDS default 1)
#   e.g. scripts/replay-site1-threads.sh build/tsan/bin/floor-localize 5
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ $# -lt 1 || ! -x "$1" ]]; then
    echo "replay-site1-threads: usage: $0 FLOOR_LOCALIZE [ROUNDS] (FLOOR_LOCALIZE: an executable floor-localize)" >&2
    exit 2
fi
tool="$1"
rounds="${2:-1}"
shared="${FLOOR_SHARED_DIR:-../shared}"
data="$shared/data/msilc-site1"
bundle=build/site1/site1.floorbundle
if [[ ! -f "$bundle" ]]; then
    echo "replay-site1-threads: $bundle not found: run scripts/evaluate-site1.sh first" >&2
    exit 1
fi
test=()
for floor in F1 F2; do
    i=0
    while IFS= read -r walk; do
        if (( i % 2 == 1 )); then test+=("$walk"); fi
        i=$((i + 1))
    done < <(find "$data/$floor/path_data_files" -maxdepth 1 -name '*.txt' | LC_ALL=C sort)
done
if [[ ${#test[@]} -eq 0 ]]; then
    echo "replay-site1-threads: no test walks under $data/F1 and $data/F2" >&2
    exit 1
fi
log=$(mktemp)
trap 'rm -f "$log"' EXIT
runs=0
for ((r = 1; r <= rounds; r++)); do
    for walk in "${test[@]}"; do
        code=0
        "$tool" replay --bundle "$bundle" --log "$walk" --format ilc --threads 2 > "$log" 2>&1 || code=$?
        if [[ $code -ne 0 ]]; then
            cat "$log" >&2
            echo "replay-site1-threads: round $r, ${walk#"$data"/}: exit $code after $runs clean replays" >&2
            exit 1
        fi
        runs=$((runs + 1))
    done
    echo "replay-site1-threads: round $r of $rounds: ${#test[@]} replays, all exited 0"
done
echo "replay-site1-threads: $rounds round(s), $runs replays of the ${#test[@]} test walks with 2 worker threads each: all exited 0"
