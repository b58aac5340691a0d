#!/usr/bin/env bash
# Opens every sample in floor-editor under a virtual X server (xvfb-run: OpenGL works there,
# unlike QT_QPA_PLATFORM=offscreen), builds its map so the plans show the navigation mesh, and
# saves the plan of every floor and the 3D view as PNG files.
# Usage: scripts/editor-screenshots.sh [output dir]   (default: build/editor-screenshots)
set -euo pipefail
cd "$(dirname "$0")/.."
editor=build/default/bin/floor-editor
out="${1:-build/editor-screenshots}"
if [ ! -x "$editor" ]; then
  echo "editor-screenshots.sh: $editor is missing; build the floor-editor target first" >&2
  exit 2
fi
command -v xvfb-run >/dev/null || { echo "editor-screenshots.sh: xvfb-run is missing (scripts/install-deps.sh installs xvfb)" >&2; exit 2; }
mkdir -p "$out"
# Autosave files of these runs go to a scratch folder, never to the user's recovery folder.
recovery="$(mktemp -d)"
trap 'rm -rf "$recovery"' EXIT
status=0
for sample in samples/*/*.floorplan.json; do
  echo "== $sample"
  if ! xvfb-run -a -s "-screen 0 1600x1000x24" "$editor" --recovery-dir "$recovery" --build --screenshot "$out" "$sample"; then
    echo "editor-screenshots.sh: failed on $sample" >&2
    status=1
  fi
done
ls -1 "$out"/*.png
exit $status
