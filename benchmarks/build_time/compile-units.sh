#!/usr/bin/env bash
# Compile time of translation units with and without some extra compiler arguments, e.g. what a
# widely included header costs every file that includes it, or what a debug-info option costs.
# Each unit is compiled REPEAT times both ways, alternating, with the flags of
# compile_commands.json, without ccache, to /dev/null; the medians of the compiler's CPU time
# (user + system: less noisy than wall time on a shared machine) are printed.
# Usage: benchmarks/build_time/compile-units.sh [-b BUILD_DIR] [-r REPEAT] -e "EXTRA ARGS" SOURCE...
#   e.g. benchmarks/build_time/compile-units.sh -e "-include nlohmann/json.hpp" mapcompiler/src/command_generate.cpp
#        benchmarks/build_time/compile-units.sh -r 1 -e -fvar-tracking-assignments libfloor/src/nav/walkable_surface.cpp
set -euo pipefail
cd "$(dirname "$0")/../.."
build=build/default
repeat=3
extra=
while getopts "b:r:e:" option; do
  case "$option" in
    b) build="$OPTARG" ;;
    r) repeat="$OPTARG" ;;
    e) extra="$OPTARG" ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if [ -z "$extra" ] || [ $# -lt 1 ]; then
  echo "usage: $0 [-b BUILD_DIR] [-r REPEAT] -e \"EXTRA ARGS\" SOURCE..." >&2
  exit 2
fi
[ -f "$build/compile_commands.json" ] || { echo "compile-units.sh: no $build/compile_commands.json (configure first)" >&2; exit 2; }

/usr/bin/python3 - "$build/compile_commands.json" "$extra" "$repeat" "$@" <<'PY'
import json, os, resource, shlex, statistics, subprocess, sys
database, extra, repeat, sources = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
entries = {os.path.realpath(e["file"]): e for e in json.load(open(database))}
def command(entry, forced):
    # The compiler's own command (CMake puts the ccache launcher outside compile_commands.json),
    # writing to /dev/null and no dependency file.
    words = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    words[words.index("-o") + 1] = "/dev/null"
    cleaned, skip = [], False
    for w in words:
        if skip:
            skip = False
        elif w in ("-MT", "-MF"):
            skip = True
        elif w != "-MD":
            cleaned.append(w)
    return cleaned + (shlex.split(extra) if forced else [])
def cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime
def seconds(entry, forced):
    start = cpu_seconds()
    subprocess.run(command(entry, forced), cwd=entry["directory"], check=True)
    return cpu_seconds() - start
print(f"with: {extra}")
print(f"{'unit (CPU seconds)':60} {'with':>9} {'without':>9} {'saved':>8}")
total_with = total_without = 0.0
for source in sources:
    entry = entries.get(os.path.realpath(source))
    if entry is None:
        sys.exit(f"compile-units.sh: {source} is not in {database}")
    timings = {True: [], False: []}
    for _ in range(repeat):
        for forced in (True, False):
            timings[forced].append(seconds(entry, forced))
    with_extra, without = statistics.median(timings[True]), statistics.median(timings[False])
    total_with += with_extra
    total_without += without
    print(f"{source:60} {with_extra:8.2f}s {without:8.2f}s {with_extra - without:7.2f}s")
print(f"{'sum of medians':60} {total_with:8.2f}s {total_without:8.2f}s {total_with - total_without:7.2f}s")
PY
