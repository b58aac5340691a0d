# Builds the MapBundle fuzz target on its own (runtime sources only, clang, ASan + UBSan) and
# runs it for a bounded time over a seed corpus of sample bundles (cmake -P). Fails on any
# finding (crash, sanitizer report, leak, timeout); prints executions and time.
# Variables: SOURCE_DIR, BUILD_DIR, MAPCOMPILER, SECONDS.

foreach(variable SOURCE_DIR BUILD_DIR MAPCOMPILER SECONDS)
    if(NOT DEFINED ${variable})
        message(FATAL_ERROR "run_fuzz.cmake needs -D${variable}=...")
    endif()
endforeach()

find_program(CLANGXX NAMES clang++ clang++-14)
if(NOT CLANGXX)
    message("SKIPPED: clang++ is not installed (the fuzz target needs libFuzzer)")
    return()
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/runtime/fuzz -B ${BUILD_DIR} -G Ninja
                        -DCMAKE_CXX_COMPILER=${CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "configuring the fuzz build failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target fuzz_map_bundle -j 2
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "building the fuzz target failed:\n${out}\n${err}")
endif()

# Seeds: small bundles of both samples, with and without grid and 3D model.
set(corpus ${BUILD_DIR}/corpus)
set(seeds ${BUILD_DIR}/seeds)
file(REMOVE_RECURSE ${seeds})
file(MAKE_DIRECTORY ${seeds} ${corpus} ${BUILD_DIR}/artifacts)
set(office ${SOURCE_DIR}/samples/office/office.floorplan.json)
set(museum ${SOURCE_DIR}/samples/museum/museum.floorplan.json)
foreach(seed "office-nogrid;${office};--no-grid" "office-grid1m;${office};--grid;--grid-spacing;1"
             "museum-grid1m;${museum};--grid;--grid-spacing;1" "museum-glb;${museum};--no-grid;--max-edge;6;--with-glb")
    list(POP_FRONT seed name source)
    execute_process(COMMAND ${MAPCOMPILER} build ${source} -o ${seeds}/${name}.floorbundle --no-timings ${seed}
                    RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "mapcompiler build ${source} failed: ${err}")
    endif()
endforeach()

execute_process(COMMAND ${BUILD_DIR}/bin/fuzz_map_bundle ${corpus} ${seeds}
                        -max_total_time=${SECONDS} -max_len=400000 -rss_limit_mb=2048 -timeout=10
                        -artifact_prefix=${BUILD_DIR}/artifacts/ -print_final_stats=1
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "Done [0-9]+ runs in [0-9]+ second" done "${err}")
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" units "${err}")
string(REGEX MATCH "cov: [0-9]+ ft: [0-9]+" coverage "${err}")
message("fuzz_map_bundle: ${done}(s); ${units}; ${coverage}; exit ${code}")
if(NOT code EQUAL 0)
    message(FATAL_ERROR "fuzz_map_bundle found a problem (exit ${code}); reproducer in ${BUILD_DIR}/artifacts/\n${err}")
endif()
