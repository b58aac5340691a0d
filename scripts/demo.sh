#!/usr/bin/env bash
# The main job on the bundled sample building: the README's first command runs this after the
# build. It grows with the pipeline: today it validates the office sample, prints what it holds,
# and compiles it into the 3D model (glTF) and one plan per floor (SVG) under build/demo/.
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
