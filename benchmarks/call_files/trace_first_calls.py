# SPDX-License-Identifier: GPL-3.0-or-later
# gdb script (gdb -batch -x trace_first_calls.py --args mapcompiler build ...): records, for every
# function of the project's .cpp files that buildMapBundle reaches, the first time it is entered
# and the project function it was called from. Written as one JSON line per function to the file
# named by CALL_FILES_OUT, in the order of those first entries. count_files.py reads it.
#
# Only functions defined in a .cpp file under libfloor/src or runtime/src count; functions inline
# in headers are not stopped at and count as part of their caller. Each breakpoint is disabled at
# its first stop, so the run stops about once per function reached.
import json
import os

import gdb

OUT = os.environ["CALL_FILES_OUT"]
# The debug information may name the checkout the objects were first compiled in (ccache), so a
# file is known by its path from the repository's root.
ROOTS = ("libfloor/src/", "runtime/src/")


def relative(path):
    for root in ROOTS:
        at = path.rfind("/" + root)
        if at >= 0 and path.endswith(".cpp"):
            return path[at + 1:]
    return None


def project_file(symtab):
    return relative(symtab.filename) if symtab is not None else None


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
            return text if text[:at].endswith("operator") else text[:at]
    return text


def frame_site(frame):
    """(function, file) of a frame, the file being the one its current line is in."""
    function = frame.function()
    if function is None:
        return None
    name = base_name(function.print_name)
    path = project_file(frame.find_sal().symtab)
    # A standard library template stopped at a project line (a lambda inlined into std::function's
    # invoker) is not a project function: it counts as part of its caller.
    return (name, path) if path and name.startswith("libfloor::") else None


records = []
seen = {}  # function -> file
state = {"exited": False}


def on_stop(event):
    if not isinstance(event, gdb.BreakpointEvent):
        return
    if state.get("returned") in event.breakpoints:
        state["done"] = True
        return
    for bp in event.breakpoints:
        bp.enabled = False
    frame = gdb.newest_frame()
    site = frame_site(frame)
    if site is None or site[0] in seen:
        return
    # The caller is the nearest frame up the stack of a function already recorded; functions not
    # stopped at (inlined, or in headers) count as part of it.
    caller = None
    older = frame.older()
    while older is not None:
        function = older.function()
        if function is not None and base_name(function.print_name) in seen:
            caller = (base_name(function.print_name), seen[base_name(function.print_name)])
            break
        older = older.older()
    seen[site[0]] = site[1]
    records.append({"function": site[0], "file": site[1],
                    "caller": caller[0] if caller else None, "caller_file": caller[1] if caller else None})


def on_exit(event):
    state["exited"] = True


gdb.execute("set pagination off")
gdb.execute("set confirm off")
gdb.execute("set breakpoint pending off")
gdb.execute("set print thread-events off")
gdb.execute("break libfloor::buildMapBundle")
gdb.events.exited.connect(on_exit)
gdb.execute("run", to_string=True)

# In buildMapBundle: a breakpoint on the first line of every libfloor function of a .cpp file,
# as `info functions` lists them (file by file, "LINE:\tDECLARATION;"). Breakpoints by name would
# also stop in the copies the compiler inlined, but placing them takes seconds each.
gdb.execute("delete")
listing = gdb.execute("info functions ^libfloor::", to_string=True)
places = set()
current = None
for line in listing.splitlines():
    if line.startswith("File "):
        current = relative(line[len("File "):].rstrip(":"))
    elif current and line[:1].isdigit() and ":" in line:
        places.add((current, int(line.split(":", 1)[0])))
for file, number in sorted(places):
    try:
        gdb.Breakpoint(file + ":" + str(number))
    except gdb.error:
        pass
root = gdb.newest_frame()
root_site = (base_name(root.function().print_name), project_file(root.function().symtab))
records.append({"function": root_site[0], "file": root_site[1], "caller": None, "caller_file": None})
seen[root_site[0]] = root_site[1]


# Where buildMapBundle returns to: a stop there ends the trace.
returned = gdb.Breakpoint("*" + hex(root.older().pc()), internal=True)
state["returned"] = returned
gdb.events.stop.connect(on_stop)
while not state["exited"] and not state.get("done"):
    gdb.execute("continue", to_string=True)

with open(OUT, "w") as out:
    for record in records:
        out.write(json.dumps(record) + "\n")
if not state["exited"]:
    gdb.execute("kill", to_string=True)
