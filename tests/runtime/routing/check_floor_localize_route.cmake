# floor-localize route on a freshly built office bundle: by place names with instructions, JSON,
# the SVG plot (identical on a second run), and clear failures (cmake -P).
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

execute_process(COMMAND ${FLOOR_LOCALIZE} route --bundle ${bundle} --from "0.02 Office" --to "1.05 Kitchen" --plot ${OUT_DIR}/a.svg
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "take the stairs 'stair-1' up to floor 'First floor'" OR NOT out MATCHES "arrive at 1.05 Kitchen")
    message(FATAL_ERROR "floor-localize route by names: exit ${code}\n${out}\n${err}")
endif()
execute_process(COMMAND ${FLOOR_LOCALIZE} route --bundle ${bundle} --from "0.02 Office" --to "1.05 Kitchen" --plot ${OUT_DIR}/b.svg
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
file(READ ${OUT_DIR}/a.svg first)
file(READ ${OUT_DIR}/b.svg second)
if(NOT code EQUAL 0 OR NOT first MATCHES "^<svg" OR NOT first MATCHES "stroke=\"#d62728\"" OR NOT first STREQUAL second)
    message(FATAL_ERROR "the route SVG is missing, has no route or differs between runs")
endif()

execute_process(COMMAND ${FLOOR_LOCALIZE} route --bundle ${bundle} --from "2,7.5,F0" --to "22,4,1" --profile step-free --json
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "\"status\": \"ok\"" OR NOT out MATCHES "\"move\": \"elevator\"" OR out MATCHES "\"move\": \"stairs\"")
    message(FATAL_ERROR "floor-localize route --json step-free: exit ${code}\n${out}\n${err}")
endif()

execute_process(COMMAND ${FLOOR_LOCALIZE} route --bundle ${bundle} --from "2,7.5,F0" --to "22,4,1" --profile step-free --avoid elevator-1
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0 OR NOT err MATCHES "no step-free route: floor 'First floor' is reachable only through elevator 'elevator-1' \\(closed\\)")
    message(FATAL_ERROR "floor-localize route with the elevator closed: exit ${code}, stderr:\n${err}")
endif()

execute_process(COMMAND ${FLOOR_LOCALIZE} route --bundle ${bundle} --from "Kitchen" --to "2,7.5,F7"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0 OR NOT err MATCHES "'Kitchen' is ambiguous" OR NOT err MATCHES "unknown floor 'F7'")
    message(FATAL_ERROR "floor-localize route with bad endpoints: exit ${code}, stderr:\n${err}")
endif()

execute_process(COMMAND ${FLOOR_LOCALIZE} route --bundle ${bundle} --from "2,7.5,F0" --to "1.05 Kitchen" --avoid no-such-door
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0 OR NOT err MATCHES "unknown element id 'no-such-door' in the closures")
    message(FATAL_ERROR "floor-localize route with an unknown closure: exit ${code}, stderr:\n${err}")
endif()
