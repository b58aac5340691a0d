# The C app on a freshly built office bundle: started in the ground-floor corridor and left lying
# still for a second, it reports a valid estimate on floor 0 within 1 m of the start (the app's
# exit code says so), and a missing bundle exits 1 (cmake -P).
# Variables: C_APP, MAPCOMPILER, SOURCE_DIR, OUT_DIR; EMULATOR (optional: what runs the program, e.g. qemu-i386).

set(C_APP ${EMULATOR} ${C_APP})

file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
execute_process(COMMAND ${MAPCOMPILER} build ${SOURCE_DIR}/samples/office/office.floorplan.json -o ${OUT_DIR}/office.floorbundle
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "mapcompiler build exited with ${code}")
endif()
execute_process(COMMAND ${C_APP} ${OUT_DIR}/office.floorbundle 28.9 11.75 0
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "estimate: valid 1, .* floor 0, ")
    message(FATAL_ERROR "floor_c_app: exit ${code}\n${out}\n${err}")
endif()
execute_process(COMMAND ${C_APP} ${OUT_DIR}/missing.floorbundle 0 0 0 RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT code EQUAL 1 OR NOT err MATCHES "cannot open")
    message(FATAL_ERROR "floor_c_app on a missing bundle: exit ${code}\n${err}")
endif()
