#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Counts the files buildMapBundle enters while `mapcompiler build` compiles a floorplan, and how
# often it returns to a file it has left (README.md here says how).
#   benchmarks/call_files/count.sh [MAPCOMPILER] [FLOORPLAN] [count_files.py options]
# Defaults: build/default/bin/mapcompiler (RelWithDebInfo) and samples/office/office.floorplan.json.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
mapcompiler=${1:-$source_dir/build/default/bin/mapcompiler}
floorplan=${2:-$source_dir/samples/office/office.floorplan.json}
[ $# -gt 2 ] && shift 2 || set --
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
FLOOR_SOURCE_DIR=$source_dir CALL_FILES_OUT=$work/calls.jsonl \
    gdb -q -batch -x "$here/trace_first_calls.py" --args "$mapcompiler" build "$floorplan" -o "$work/out.floorbundle" \
    > "$work/gdb.log" 2>&1 || { tail -20 "$work/gdb.log" >&2; exit 1; }
[ -s "$work/calls.jsonl" ] || { tail -20 "$work/gdb.log" >&2; exit 1; }
python3 "$here/count_files.py" "$work/calls.jsonl" "$@"
