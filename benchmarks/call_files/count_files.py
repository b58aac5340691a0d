#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Counts the files a reader enters following buildMapBundle through the code.

Reads the first-call records of trace_first_calls.py (one JSON object a line: function, file,
caller, caller_file) and walks the call tree they make depth first, each function once, its
callees in the order they were first entered. Printed:

- files: the distinct .cpp files entered;
- entries: calls that enter a file other than the caller's;
- returns to files already left: those of the entries whose file was entered before.

With --files, the files with how often each is entered; with --reentries, each re-entry (caller
file -> callee, and where the callee's file was first entered from)."""
import argparse
import collections
import json
import sys


def base_name(name):
    """A function's name without its parameter list: inlined frames are named without one."""
    text = name.strip()
    if text.endswith(" const"):
        text = text[: -len(" const")]
    if not text.endswith(")"):
        return text
    depth = 0
    for at in range(len(text) - 1, -1, -1):
        depth += {")": 1, "(": -1}.get(text[at], 0)
        if depth == 0:
            return text[:at] if not text[:at].endswith("operator") else text
    return text


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("records")
    parser.add_argument("--files", action="store_true")
    parser.add_argument("--reentries", action="store_true")
    args = parser.parse_args()

    with open(args.records) as f:
        records = [json.loads(line) for line in f if line.strip()]
    if not records:
        sys.exit(args.records + ": no records")
    children = collections.defaultdict(list)
    file_of = {}
    for r in records:
        r["function"] = base_name(r["function"])
        if r["caller"] is not None:
            r["caller"] = base_name(r["caller"])
    for r in records:
        file_of.setdefault(r["function"], r["file"])
        if r["caller"] is not None:
            children[r["caller"]].append(r["function"])
    root = records[0]["function"]
    # Functions whose caller the trace did not see (run on another thread from a pool, or reached
    # through a frame without debug information) hang from the root, in the order they came.
    reached = {root}
    stack = [root]
    while stack:
        for child in children[stack.pop()]:
            if child not in reached:
                reached.add(child)
                stack.append(child)
    orphans = list(dict.fromkeys(r["function"] for r in records[1:] if r["function"] not in reached))
    children[root].extend(orphans)

    entered = collections.Counter({file_of[root]: 1})
    first_from = {file_of[root]: None}
    entries = 0
    reentries = []
    visited = set()

    def walk(function):
        visited.add(function)
        here = file_of[function]
        for child in children[function]:
            if child in visited:
                continue
            there = file_of[child]
            if there != here:
                nonlocal entries
                entries += 1
                if there in entered:
                    reentries.append((here, child, there, first_from[there]))
                else:
                    first_from[there] = here
                entered[there] += 1
            walk(child)

    sys.setrecursionlimit(100000)
    walk(root)
    print("functions %d (%d without a caller seen), files %d, entries %d, returns to files already left %d"
          % (len(file_of), len(orphans), len(entered), entries, len(reentries)))
    if args.files:
        for path, count in sorted(entered.items(), key=lambda item: (-item[1], item[0])):
            print("%3d %s" % (count, path))
    if args.reentries:
        for here, child, there, first in reentries:
            print("%s -> %s  [%s, first entered from %s]" % (here, child.split("(")[0], there, first))


if __name__ == "__main__":
    main()
