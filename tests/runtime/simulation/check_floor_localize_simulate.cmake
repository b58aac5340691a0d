# floor-localize simulate on a freshly built office bundle (cmake -P): the same seed gives the
# same bytes, `floor-localize pdr` reads the log back and scores it against its ground truth,
# and a bad waypoint line fails naming the file and line.
# Variables: FLOOR_LOCALIZE, MAPCOMPILER, SOURCE_DIR, OUT_DIR.

file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
execute_process(COMMAND ${MAPCOMPILER} build ${SOURCE_DIR}/samples/office/office.floorplan.json -o ${OUT_DIR}/office.floorbundle
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "mapcompiler build exited with ${code}")
endif()

set(waypoints ${SOURCE_DIR}/tests/runtime/simulation/office.waypoints)
foreach(name a b)
    execute_process(COMMAND ${FLOOR_LOCALIZE} simulate --bundle ${OUT_DIR}/office.floorbundle --waypoints ${waypoints}
                            --seed 3 -o ${OUT_DIR}/walk-${name}.log
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT code EQUAL 0 OR NOT out MATCHES "elevator rides: +1" OR NOT out MATCHES "on stairs")
        message(FATAL_ERROR "floor-localize simulate: exit ${code}\n${out}\n${err}")
    endif()
endforeach()
file(SHA256 ${OUT_DIR}/walk-a.log hash_a)
file(SHA256 ${OUT_DIR}/walk-b.log hash_b)
if(NOT hash_a STREQUAL hash_b)
    message(FATAL_ERROR "floor-localize simulate: the same seed gave different logs")
endif()
if(EXISTS ${OUT_DIR}/walk-a.log.partial)
    message(FATAL_ERROR "floor-localize simulate left its temporary file behind")
endif()

execute_process(COMMAND ${FLOOR_LOCALIZE} pdr --log ${OUT_DIR}/walk-a.log
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "skipped lines: +0" OR NOT out MATCHES "ground truth points: +[1-9]")
    message(FATAL_ERROR "floor-localize pdr on the simulated log: exit ${code}\n${out}\n${err}")
endif()

file(WRITE ${OUT_DIR}/bad.waypoints "28.9 11.75 0\n20.0 11.1 no-such-floor 5 stairs\n")
execute_process(COMMAND ${FLOOR_LOCALIZE} simulate --bundle ${OUT_DIR}/office.floorbundle --waypoints ${OUT_DIR}/bad.waypoints
                        -o ${OUT_DIR}/bad.log
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0 OR NOT err MATCHES "bad.waypoints:2: floor 'no-such-floor'" OR EXISTS ${OUT_DIR}/bad.log)
    message(FATAL_ERROR "floor-localize simulate with a bad waypoint file: exit ${code}, stderr:\n${err}")
endif()
