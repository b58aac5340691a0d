#!/usr/bin/env bash
# The localizer on real data: ILC site 1 (a five-floor mall, ../shared/data/msilc-site1).
# The map bundle is built from the floor maps and the Wi-Fi of the TRAINING walks only (every
# second survey walk of F1 and F2, sorted by file name: index 0, 2, 4, ...); the other walks
# (index 1, 3, 5, ...) are the TEST walks, replayed by `floor-localize evaluate` with an unknown
# start on an unknown floor and scored at their waypoints. Nothing is tuned to this site.
# Outputs in build/site1/: the floorplan, the bundle, evaluate.json and plots/.
# Usage: scripts/evaluate-site1.sh [extra floor-localize evaluate options, e.g. --particles 2000]
# SITE1_SPLIT=validation: a split inside the training walks only (fit on index 0, 4, 8, ...,
# replay 2, 6, 10, ...), for choosing defaults without looking at the test walks.
# SITE1_WALK_IMPORT_ARGS: extra `import ilc-walks` options (e.g. "--max-reading-age 0").
# With either set, outputs go to build/site1-<split>/.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/default/bin
shared="${FLOOR_SHARED_DIR:-../shared}"
data="$shared/data/msilc-site1"
split="${SITE1_SPLIT:-test}"
if [[ "$split" != test && "$split" != validation ]]; then
    echo "evaluate-site1: SITE1_SPLIT must be test or validation, not '$split'" >&2
    exit 2
fi
read -r -a walkImportArgs <<< "${SITE1_WALK_IMPORT_ARGS:-}"
out=build/site1
if [[ "$split" != test || ${#walkImportArgs[@]} -gt 0 ]]; then out="build/site1-$split"; fi

if [[ ! -d "$data/F1/path_data_files" || ! -d "$data/F2/path_data_files" ]]; then
    echo "evaluate-site1: the ILC site-1 data is absent: $data/F1/path_data_files and F2/path_data_files not found" >&2
    echo "evaluate-site1: put the data under ../shared/data (or set FLOOR_SHARED_DIR); nothing was run" >&2
    exit 1
fi
for tool in mapcompiler floor-localize; do
    if [[ ! -x "$bin/$tool" ]]; then
        echo "evaluate-site1: $bin/$tool not found; build it first: cmake --build build/default --target ${tool/-/_}" >&2
        exit 1
    fi
done
mkdir -p "$out"

training=()
test=()
for floor in F1 F2; do
    i=0
    while IFS= read -r walk; do
        if [[ "$split" == test ]]; then
            if (( i % 2 == 0 )); then training+=("$walk"); else test+=("$walk"); fi
        else
            if (( i % 4 == 0 )); then training+=("$walk"); elif (( i % 4 == 2 )); then test+=("$walk"); fi
        fi
        i=$((i + 1))
    done < <(find "$data/$floor/path_data_files" -maxdepth 1 -name '*.txt' | LC_ALL=C sort)
done

echo "== training walks (${#training[@]}): Wi-Fi models fitted to these; never replayed"
for walk in "${training[@]}"; do echo "   train  ${walk#"$data"/}"; done
echo "== test walks (${#test[@]}): replayed and scored; their Wi-Fi never enters the bundle"
for walk in "${test[@]}"; do echo "   test   ${walk#"$data"/}"; done
echo

plan="$out/site1.floorplan.json"
fitted="$out/site1-fitted.floorplan.json"
bundle="$out/site1.floorbundle"
echo "== mapcompiler import ilc (all five floors) -> $plan"
"$bin/mapcompiler" import ilc "$data/B1" "$data/F1" "$data/F2" "$data/F3" "$data/F4" -o "$plan" --name "ILC site 1" 2> "$out/import.log" \
    || { cat "$out/import.log" >&2; exit 1; }
echo "== mapcompiler import ilc-walks (the ${#training[@]} training walks) -> $plan"
"$bin/mapcompiler" import ilc-walks "$plan" "${training[@]}" -o "$plan" "${walkImportArgs[@]}" 2>> "$out/import.log" \
    || { cat "$out/import.log" >&2; exit 1; }
echo "== mapcompiler fit-wifi (oLDCPFi on the training walks; an access point per BSSID seen >= 8 times) -> $fitted"
"$bin/mapcompiler" fit-wifi "$plan" --model ldc-per-floor-inside --split none --add-access-points 8 --prior-weight 10 \
    -o "$fitted" 2> "$out/fit-wifi.log" || { cat "$out/fit-wifi.log" >&2; exit 1; }
echo "== mapcompiler build --no-grid -> $bundle"
"$bin/mapcompiler" build "$fitted" --wifi-model ldc-per-floor-inside --prediction-threshold -95 --no-grid --no-timings \
    -o "$bundle" > "$out/build.log" 2>&1 || { cat "$out/build.log" >&2; exit 1; }
echo
echo "== floor-localize evaluate on the ${#test[@]} test walks (unknown start, unknown floor; smoothed over the whole walk)"
"$bin/floor-localize" evaluate --bundle "$bundle" --smooth full --json "$out/evaluate.json" --plots "$out/plots" "$@" \
    "${test[@]}"
echo
echo "written: $bundle, $out/evaluate.json, $out/plots/ (error-cdf.svg, one walk-*.svg per test walk)"
