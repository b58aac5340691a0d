# Every documented exit code of floor-localize (docs/floor-localize.md, "Exit codes") from a
# command that must give it, on a freshly built office bundle (cmake -P). Code 5 (internal error)
# has no input that triggers it.
# Variables: FLOOR_LOCALIZE, MAPCOMPILER, SOURCE_DIR, OUT_DIR; EMULATOR (optional: what runs the program, e.g. qemu-i386).

set(FLOOR_LOCALIZE ${EMULATOR} ${FLOOR_LOCALIZE})

file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
execute_process(COMMAND ${MAPCOMPILER} build ${SOURCE_DIR}/samples/office/office.floorplan.json -o ${OUT_DIR}/office.floorbundle
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "mapcompiler build exited with ${code}")
endif()
set(bundle ${OUT_DIR}/office.floorbundle)
set(data ${SOURCE_DIR}/tests/data)

# expect(CODE STDERR_REGEX what... -- args...): runs floor-localize with args, checks the exit code
# and that stderr matches (an empty regex: stderr is not checked).
function(expect expected pattern what)
    execute_process(COMMAND ${FLOOR_LOCALIZE} ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT code EQUAL expected OR (NOT pattern STREQUAL "" AND NOT err MATCHES "${pattern}"))
        message(FATAL_ERROR "${what}: exit ${code}, expected ${expected} and stderr matching '${pattern}'; stderr:\n${err}")
    endif()
endfunction()

# 0: success.
expect(0 "" "info on a good bundle" info --bundle ${bundle})
expect(0 "" "--help" route --help)
execute_process(COMMAND ${FLOOR_LOCALIZE} simulate --bundle ${bundle} --waypoints ${SOURCE_DIR}/tests/runtime/simulation/office.waypoints
                        --seed 1 --duration-limit 20 -o ${OUT_DIR}/walk.log
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "simulate: exit ${code}\n${err}")
endif()

# 1: an input file that cannot be read or is damaged or invalid.
expect(1 "truncated" "info on a truncated bundle" info --bundle ${data}/bundles/office-truncated.floorbundle)
expect(1 "bad-magic" "replay with a floorplan as the bundle"
       replay --bundle ${SOURCE_DIR}/samples/office/office.floorplan.json --log ${OUT_DIR}/walk.log)
expect(1 "" "pdr on a log without a header" pdr --log ${data}/logs/native_no_header.log --format native)
file(WRITE ${OUT_DIR}/bad.waypoints "28.9 11.75 0\n20.0 11.1 no-such-floor 5 stairs\n")
expect(1 "bad.waypoints:2: floor 'no-such-floor'" "simulate with a bad waypoint file"
       simulate --bundle ${bundle} --waypoints ${OUT_DIR}/bad.waypoints -o ${OUT_DIR}/bad.log)

# 2: usage errors, the command line's own (CLI11) and those the commands find.
expect(2 "A subcommand is required" "no subcommand")
expect(2 "--bundle is required" "info without --bundle" info)
expect(2 "File does not exist" "a bundle path that does not exist" info --bundle ${OUT_DIR}/none.floorbundle)
expect(2 "choose one" "replay with two smoothings" replay --bundle ${bundle} --log ${OUT_DIR}/walk.log --smooth full --smooth-lag 5)
expect(2 "uphill not in" "route with an unknown profile" route --bundle ${bundle} --from "0.02 Office" --to "1.05 Kitchen" --profile uphill)
expect(2 "unknown floor 'F7'" "route to an unknown floor" route --bundle ${bundle} --from "0.02 Office" --to "2,7.5,F7")
expect(2 "unknown element id 'no-such-door' in the closures" "route with an unknown closure"
       route --bundle ${bundle} --from "2,7.5,F0" --to "1.05 Kitchen" --avoid no-such-door)
expect(2 "--world-p0: the sd must be >= 0" "simulate with a bad world option" simulate --bundle ${bundle} --world-p0=-40,-2 -o ${OUT_DIR}/bad.log)

# 3: an output that cannot be written.
expect(3 "cannot write" "simulate into a missing folder"
       simulate --bundle ${bundle} --waypoints ${SOURCE_DIR}/tests/runtime/simulation/office.waypoints -o ${OUT_DIR}/no-such-dir/walk.log)
expect(3 "cannot write" "route plot into a missing folder"
       route --bundle ${bundle} --from "0.02 Office" --to "1.05 Kitchen" --plot ${OUT_DIR}/no-such-dir/route.svg)
# An output path that is a folder: refused, and the folder and what is in it stay as they were.
file(MAKE_DIRECTORY ${OUT_DIR}/a-folder)
file(WRITE ${OUT_DIR}/a-folder/kept.txt "kept")
expect(3 "cannot replace .*/a-folder: Is a directory" "simulate onto a folder"
       simulate --bundle ${bundle} --waypoints ${SOURCE_DIR}/tests/runtime/simulation/office.waypoints
       --duration-limit 20 -o ${OUT_DIR}/a-folder)
file(READ ${OUT_DIR}/a-folder/kept.txt kept)
file(GLOB left RELATIVE ${OUT_DIR}/a-folder ${OUT_DIR}/a-folder/* ${OUT_DIR}/a-folder.tmp-*)
if(NOT IS_DIRECTORY ${OUT_DIR}/a-folder OR NOT kept STREQUAL "kept" OR NOT left STREQUAL "kept.txt")
    message(FATAL_ERROR "simulate onto a folder changed it: ${left}")
endif()

# 4: a bundle of a newer major format version.
expect(4 "version-too-new" "info on a version-9 bundle" info --bundle ${data}/bundles/office-version9.floorbundle)
expect(4 "version-too-new" "route on a version-9 bundle" route --bundle ${data}/bundles/office-version9.floorbundle --from "0,0,0" --to "1,1,0")

# 6: no route.
expect(6 "no step-free route" "route step-free with the only elevator closed"
       route --bundle ${bundle} --from "2,7.5,F0" --to "22,4,1" --profile step-free --avoid elevator-1)
