# floor-localize info --bundle on a freshly built bundle (exit 0, the counts printed) and on a
# damaged one (non-zero exit naming the status) (cmake -P).
# Variables: FLOOR_LOCALIZE, MAPCOMPILER, SOURCE_DIR, OUT_DIR; EMULATOR (optional: what runs the program, e.g. qemu-i386).

set(FLOOR_LOCALIZE ${EMULATOR} ${FLOOR_LOCALIZE})

file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
execute_process(COMMAND ${MAPCOMPILER} build ${SOURCE_DIR}/samples/office/office.floorplan.json -o ${OUT_DIR}/office.floorbundle
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "mapcompiler build exited with ${code}")
endif()

execute_process(COMMAND ${FLOOR_LOCALIZE} info --bundle ${OUT_DIR}/office.floorbundle
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "navigation mesh: [1-9][0-9]* vertices" OR NOT out MATCHES "access points: +8 \\(8 with a model\\)")
    message(FATAL_ERROR "floor-localize info on the office bundle: exit ${code}\n${out}\n${err}")
endif()

execute_process(COMMAND ${FLOOR_LOCALIZE} info --bundle ${SOURCE_DIR}/tests/data/bundles/office-truncated.floorbundle
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0 OR NOT err MATCHES "truncated: file has 1000 bytes")
    message(FATAL_ERROR "floor-localize info on a truncated bundle: exit ${code}, stderr:\n${err}")
endif()

execute_process(COMMAND ${FLOOR_LOCALIZE} info --bundle ${SOURCE_DIR}/samples/office/office.floorplan.json
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0 OR NOT err MATCHES "bad-magic")
    message(FATAL_ERROR "floor-localize info on a floorplan: exit ${code}, stderr:\n${err}")
endif()
