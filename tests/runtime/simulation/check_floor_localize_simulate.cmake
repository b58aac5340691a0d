# floor-localize simulate on a freshly built office bundle (cmake -P): the same seed gives the
# same bytes, the header describes the radio world and another --world-seed changes only the
# radio, `floor-localize pdr` reads the log back and scores it against its ground truth, and a
# bad waypoint line or world option fails naming the file and line or the option.
# Variables: FLOOR_LOCALIZE, MAPCOMPILER, SOURCE_DIR, OUT_DIR; EMULATOR (optional: what runs the program, e.g. qemu-i386).

set(FLOOR_LOCALIZE ${EMULATOR} ${FLOOR_LOCALIZE})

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

# The header says how the radio world was drawn; another world seed changes the radio only.
file(STRINGS ${OUT_DIR}/walk-a.log header REGEX "^#")
if(NOT header MATCHES "radio world: seed 3, drawn by the simulator" OR NOT header MATCHES "P0 ~ N\\(-40.0, 5.0\\^2\\) dBm"
   OR NOT header MATCHES "correlation exp\\(-d / 3.0 m\\)" OR NOT header MATCHES "8 APs at their known positions, 0 at the bundle's estimated")
    message(FATAL_ERROR "floor-localize simulate: the log's header does not describe the radio world:\n${header}")
endif()
execute_process(COMMAND ${FLOOR_LOCALIZE} simulate --bundle ${OUT_DIR}/office.floorbundle --waypoints ${waypoints}
                        --seed 3 --world-seed 4 --world-p0 -45,3 --world-shadowing 6,5 -o ${OUT_DIR}/walk-world4.log
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "radio world: +seed 4, 8 APs")
    message(FATAL_ERROR "floor-localize simulate --world-seed 4: exit ${code}\n${out}\n${err}")
endif()
file(STRINGS ${OUT_DIR}/walk-a.log truth_a REGEX " TRUTH ")
file(STRINGS ${OUT_DIR}/walk-world4.log truth_b REGEX " TRUTH ")
file(STRINGS ${OUT_DIR}/walk-a.log wifi_a REGEX " WIFI ")
file(STRINGS ${OUT_DIR}/walk-world4.log wifi_b REGEX " WIFI ")
file(STRINGS ${OUT_DIR}/walk-world4.log header_b REGEX "^#")
list(LENGTH truth_a truth_count)
if(truth_count LESS 100 OR NOT truth_a STREQUAL truth_b OR wifi_a STREQUAL wifi_b OR NOT header_b MATCHES "P0 ~ N\\(-45.0, 3.0\\^2\\)"
   OR NOT header_b MATCHES "sd 6.0 dB \\(Wi-Fi\\).*exp\\(-d / 5.0 m\\)")
    message(FATAL_ERROR "floor-localize simulate --world-seed 4: the walk should stay and the radio change")
endif()
execute_process(COMMAND ${FLOOR_LOCALIZE} simulate --bundle ${OUT_DIR}/office.floorbundle --world-shadowing 4,0 -o ${OUT_DIR}/bad-world.log
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0 OR NOT err MATCHES "--world-shadowing: the correlation length must be > 0 m" OR EXISTS ${OUT_DIR}/bad-world.log)
    message(FATAL_ERROR "floor-localize simulate --world-shadowing 4,0: exit ${code}, stderr:\n${err}")
endif()
execute_process(COMMAND ${FLOOR_LOCALIZE} simulate --bundle ${OUT_DIR}/office.floorbundle --world-p0=-40,-2 -o ${OUT_DIR}/bad-world.log
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0 OR NOT err MATCHES "--world-p0: the sd must be >= 0" OR EXISTS ${OUT_DIR}/bad-world.log)
    message(FATAL_ERROR "floor-localize simulate --world-p0=-40,-2: exit ${code}, stderr:\n${err}")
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
