# floor-localize evaluate's walk workers (cmake -P): four simulated walks through the office
# bundle of the fixture runtime.threads_bundle, evaluated on 1 and on 4 threads with the
# smoothed track beside the real-time one; the tables and the JSON must be byte-identical, and
# both runs must exit 0.
# Variables: FLOOR_LOCALIZE, BUNDLE, SOURCE_DIR, OUT_DIR.

file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
set(logs)
foreach(seed 11 12 13 14)
    execute_process(COMMAND ${FLOOR_LOCALIZE} simulate --bundle ${BUNDLE} --waypoints ${SOURCE_DIR}/tests/runtime/simulation/office.waypoints
                            --seed ${seed} -o ${OUT_DIR}/walk-${seed}.log
                    RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "floor-localize simulate --seed ${seed}: exit ${code}\n${err}")
    endif()
    list(APPEND logs ${OUT_DIR}/walk-${seed}.log)
endforeach()

foreach(threads 1 4)
    execute_process(COMMAND ${FLOOR_LOCALIZE} evaluate --bundle ${BUNDLE} --particles 600 --seed 3 --smooth full
                            --threads ${threads} --json ${OUT_DIR}/eval-${threads}.json ${logs}
                    RESULT_VARIABLE code OUTPUT_VARIABLE out_${threads} ERROR_VARIABLE err)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "floor-localize evaluate --threads ${threads}: exit ${code}\n${out_${threads}}\n${err}")
    endif()
endforeach()
if(NOT out_1 STREQUAL out_4)
    message(FATAL_ERROR "floor-localize evaluate: the tables differ between --threads 1 and 4:\n${out_1}\n---\n${out_4}")
endif()
file(SHA256 ${OUT_DIR}/eval-1.json hash_1)
file(SHA256 ${OUT_DIR}/eval-4.json hash_4)
if(NOT hash_1 STREQUAL hash_4)
    message(FATAL_ERROR "floor-localize evaluate: the JSON differs between --threads 1 and 4")
endif()
file(READ ${OUT_DIR}/eval-1.json json)
string(JSON walks LENGTH "${json}" walks)
string(JSON pooled_walks GET "${json}" pooled real_time walks)
if(NOT walks EQUAL 4 OR NOT pooled_walks EQUAL 4)
    message(FATAL_ERROR "floor-localize evaluate: ${walks} walks in the JSON, ${pooled_walks} pooled; expected 4 and 4")
endif()
message(STATUS "floor-localize evaluate, 4 walks on 1 and 4 threads: identical\n${out_1}")
