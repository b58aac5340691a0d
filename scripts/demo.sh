#!/usr/bin/env bash
# The main job on the bundled sample building: the README's first command runs this after the
# build: it validates the office sample, prints what it holds, compiles it into the 3D model
# (glTF), one plan per floor (SVG) and the map bundle, then simulates a walk through the building
# and replays it with the localizer, so the whole chain is seen working. Outputs: build/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/default/bin
sample=samples/office/office.floorplan.json
out=build/demo
mkdir -p "$out"

echo "== mapcompiler validate $sample"
"$bin/mapcompiler" validate "$sample"
echo
echo "== mapcompiler info $sample"
"$bin/mapcompiler" info "$sample"
echo
echo "== mapcompiler export $sample -o $out/office.glb"
"$bin/mapcompiler" export "$sample" -o "$out/office.glb"
echo
echo "== mapcompiler export $sample --format svg -o $out/office.svg"
"$bin/mapcompiler" export "$sample" --format svg -o "$out/office.svg"
echo
echo "== mapcompiler build $sample -o $out/office.floorbundle"
"$bin/mapcompiler" build "$sample" -o "$out/office.floorbundle"
echo
echo "== floor-localize simulate --bundle $out/office.floorbundle --seed 1 -o $out/walk.log"
"$bin/floor-localize" simulate --bundle "$out/office.floorbundle" --seed 1 -o "$out/walk.log"
echo
echo "== floor-localize replay --bundle $out/office.floorbundle --log $out/walk.log (unknown start)"
"$bin/floor-localize" replay --bundle "$out/office.floorbundle" --log "$out/walk.log" --seed 1 \
    -o "$out/track.csv" --plot "$out/replay.svg"
echo
echo "demo outputs in $out/: office.glb, office-*.svg, office.floorbundle, walk.log, track.csv, replay*.svg"
