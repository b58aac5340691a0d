# --timeout and --max-memory (docs/limits.md "Time and memory caps"), cmake -P. On generated
# buildings that take longer and more memory than the caps:
#   build --timeout 1 on a floor of 589 walls and 549 doors (its walkable surface alone takes
#   5 s or more) stops within 3 s with exit code 6, the message names the option and the stage,
#   and neither the bundle nor a temporary file is left;
#   plan and info --nav stop the same way;
#   build --max-memory 24 on the same floor stops in the walkable surface (CGAL) with the memory
#   message, exit code 6, no crash;
#   build --max-memory 64 on 30 000 access points over a 60 x 60 m floor (over 100 million
#   prediction values) stops with exit code 6 and the memory message, not a crash or a kill;
#   a small building still builds under both caps (a sanitizer build refuses --max-memory, and
#   the memory checks are left out there).
# Variables: MAPCOMPILER, SOURCE_DIR, OUT_DIR.

file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})

function(run_ok)
    execute_process(COMMAND ${MAPCOMPILER} ${ARGN} RESULT_VARIABLE code ERROR_VARIABLE errors OUTPUT_QUIET)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "mapcompiler ${ARGN} exited with ${code}: ${errors}")
    endif()
endfunction()

# Runs mapcompiler, requires exit code 6 and stderr matching `pattern`; sets `seconds` in the caller.
function(run_stopped pattern)
    string(TIMESTAMP start "%s%f")
    execute_process(COMMAND ${MAPCOMPILER} ${ARGN} RESULT_VARIABLE code ERROR_VARIABLE errors OUTPUT_VARIABLE output)
    string(TIMESTAMP end "%s%f")
    math(EXPR milliseconds "(${end} - ${start}) / 1000")
    if(NOT code EQUAL 6)
        message(FATAL_ERROR "mapcompiler ${ARGN} exited with ${code}, expected 6:\n${errors}")
    endif()
    if(NOT errors MATCHES "${pattern}")
        message(FATAL_ERROR "mapcompiler ${ARGN}: stderr does not match '${pattern}':\n${errors}")
    endif()
    if(NOT output STREQUAL "")
        message(FATAL_ERROR "mapcompiler ${ARGN} printed a result although it stopped:\n${output}")
    endif()
    string(REPLACE ";" " " shown "${ARGN}")
    message("mapcompiler ${shown}: exit 6 after ${milliseconds} ms\n${errors}")
    set(seconds_ms ${milliseconds} PARENT_SCOPE)
endfunction()

# Only the inputs are left in OUT_DIR: no output, no temporary of an atomic save.
function(require_only_inputs)
    file(GLOB left RELATIVE ${OUT_DIR} ${OUT_DIR}/*)
    list(REMOVE_ITEM left doors.floorplan.json aps.floorplan.json)
    if(left)
        message(FATAL_ERROR "files left after a stopped command: ${left}")
    endif()
endfunction()

run_ok(generate --floors 1 --size 150x130 --aps 0 --seed 1 -o ${OUT_DIR}/doors.floorplan.json)

set(timeout_message "stopped by --timeout 1 \\(seconds\\): still running in stage")
run_stopped("${timeout_message} \\[2/6\\] walkable-surface after 1\\.[0-9][0-9] s, peak resident memory [0-9]+ MiB; no bundle written"
            build ${OUT_DIR}/doors.floorplan.json -o ${OUT_DIR}/doors.floorbundle --timeout 1)
# The watchdog wakes at the deadline: the second and a half beyond it is the process's start and
# reading the input on a loaded machine.
if(seconds_ms GREATER 3000)
    message(FATAL_ERROR "build --timeout 1 took ${seconds_ms} ms, more than 3 s")
endif()
require_only_inputs()

run_stopped("${timeout_message} build \\[2/6\\] walkable-surface after 1\\.[0-9][0-9] s.*; no plan written"
            plan ${OUT_DIR}/doors.floorplan.json --timeout 1)
run_stopped("${timeout_message} navigation \\(walkable surface, mesh, grid\\) after 1\\.[0-9][0-9] s.*; nothing written"
            info ${OUT_DIR}/doors.floorplan.json --nav --timeout 1)
require_only_inputs()

# A sanitizer build (the asan preset) refuses --max-memory by name: its shadow memory is data.
execute_process(COMMAND ${MAPCOMPILER} build ${SOURCE_DIR}/samples/office/office.floorplan.json -o ${OUT_DIR}/office.floorbundle
                        --max-memory 64 --timeout 60
                RESULT_VARIABLE code ERROR_VARIABLE errors OUTPUT_QUIET)
if(code EQUAL 2 AND errors MATCHES "--max-memory is not available in a sanitizer build")
    message("a sanitizer build: --max-memory is refused with a usage error, its checks are left out")
    return()
endif()
# What the caps do not stop: the office sample builds within 64 MiB and 60 s.
if(NOT code EQUAL 0 OR NOT EXISTS ${OUT_DIR}/office.floorbundle)
    message(FATAL_ERROR "build of the office under --max-memory 64 --timeout 60 exited with ${code}: ${errors}")
endif()
file(REMOVE ${OUT_DIR}/office.floorbundle)

# Out of memory inside the exact polygon booleans (CGAL), where unwinding is not safe: the same
# message, no crash.
run_stopped("mapcompiler: build: stopped by --max-memory 24 \\(MiB\\): out of memory in stage \\[2/6\\] walkable-surface after [0-9.]+ s, peak resident memory [0-9]+ MiB; no bundle written"
            build ${OUT_DIR}/doors.floorplan.json -o ${OUT_DIR}/doors.floorbundle --max-memory 24)
require_only_inputs()

run_ok(generate --floors 1 --size 60x60 --aps 30000 --seed 1 -o ${OUT_DIR}/aps.floorplan.json)
run_stopped("mapcompiler: build: stopped by --max-memory 64 \\(MiB\\): out of memory in stage \\[[0-9]/6\\] [a-z-]+ after [0-9.]+ s, peak resident memory [0-9]+ MiB; no bundle written"
            build ${OUT_DIR}/aps.floorplan.json -o ${OUT_DIR}/aps.floorbundle --max-memory 64)
require_only_inputs()

