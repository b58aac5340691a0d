#!/usr/bin/env bash
# The main job on the bundled sample building: the README's first command runs this after the
# build. It grows with the pipeline: today it validates the office sample and prints what it holds.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/default/bin
sample=samples/office/office.floorplan.json

echo "== mapcompiler validate $sample"
"$bin/mapcompiler" validate "$sample"
echo
echo "== mapcompiler info $sample"
"$bin/mapcompiler" info "$sample"
