# The libFuzzer targets of the runtime (runtime/fuzz) or of libfloor (libfloor/fuzz), each suite in
# its own build (clang, ASan + UBSan) of only what its targets link, run for a bounded time each
# (cmake -P).
#   -DBUILD_ONLY=ON   configures and builds every target of the suite (the CTest fixtures
#                     runtime.fuzz_build and libfloor.fuzz_build)
#   -DFUZZER=fuzz_x   runs one target over its seeds: fixtures and samples of its input, and
#                     tests/data/regressions/fuzz/<x>/ (every finding so far, so a regression
#                     fails at once). Fails on any finding (crash, sanitizer report, leak,
#                     timeout); prints executions and time.
# Variables: SOURCE_DIR, BUILD_DIR, SUITE (runtime or libfloor; default runtime), and for a run
# SECONDS and, for the runtime's targets, MAPCOMPILER. Skipped without clang.

if(NOT DEFINED SUITE)
    set(SUITE runtime)
endif()
if(NOT SUITE MATCHES "^(runtime|libfloor)$")
    message(FATAL_ERROR "run_fuzz.cmake: SUITE is runtime or libfloor, not '${SUITE}'")
endif()

foreach(variable SOURCE_DIR BUILD_DIR)
    if(NOT DEFINED ${variable})
        message(FATAL_ERROR "run_fuzz.cmake needs -D${variable}=...")
    endif()
endforeach()

find_program(CLANGXX NAMES clang++ clang++-14)
if(NOT CLANGXX)
    message("SKIPPED: clang++ is not installed (the fuzz targets need libFuzzer)")
    return()
endif()

if(BUILD_ONLY)
    execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/${SUITE}/fuzz -B ${BUILD_DIR} -G Ninja
                            -DCMAKE_CXX_COMPILER=${CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "configuring the fuzz build failed:\n${out}\n${err}")
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} -j 2
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "building the fuzz targets failed:\n${out}\n${err}")
    endif()
    return()
endif()

set(needed FUZZER SECONDS)
if(SUITE STREQUAL "runtime")
    list(APPEND needed MAPCOMPILER)  # the bundles among the seeds
endif()
foreach(variable IN LISTS needed)
    if(NOT DEFINED ${variable})
        message(FATAL_ERROR "run_fuzz.cmake needs -D${variable}=...")
    endif()
endforeach()
if(NOT EXISTS ${BUILD_DIR}/bin/${FUZZER})
    message(FATAL_ERROR "${BUILD_DIR}/bin/${FUZZER} is missing: the fixture ${SUITE}.fuzz_build did not build it")
endif()

set(seeds ${BUILD_DIR}/seeds/${FUZZER})
set(corpus ${BUILD_DIR}/corpus/${FUZZER})
set(artifacts ${BUILD_DIR}/artifacts/${FUZZER})
file(REMOVE_RECURSE ${seeds})
file(MAKE_DIRECTORY ${seeds} ${corpus} ${artifacts})

function(build_bundle name source)
    execute_process(COMMAND ${MAPCOMPILER} build ${source} -o ${seeds}/${name}.floorbundle --no-timings ${ARGN}
                    RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "mapcompiler build ${source} failed: ${err}")
    endif()
endfunction()

set(office ${SOURCE_DIR}/samples/office/office.floorplan.json)
set(museum ${SOURCE_DIR}/samples/museum/museum.floorplan.json)
set(environment "")
set(max_len 65536)
string(REGEX REPLACE "^fuzz_" "" input_kind ${FUZZER})
if(FUZZER STREQUAL "fuzz_map_bundle")
    # Small bundles of both samples, with and without grid and 3D model.
    build_bundle(office-nogrid ${office} --no-grid)
    build_bundle(office-grid1m ${office} --grid --grid-spacing 1)
    build_bundle(museum-grid1m ${museum} --grid --grid-spacing 1)
    build_bundle(museum-glb ${museum} --no-grid --max-edge 6 --with-glb)
    set(max_len 400000)
elseif(FUZZER STREQUAL "fuzz_c_api")
    # The calls run against the office bundle unless the input brings its own.
    build_bundle(office ${office})
    file(RENAME ${seeds}/office.floorbundle ${BUILD_DIR}/office-for-c-api.floorbundle)
    set(environment FLOOR_FUZZ_BUNDLE=${BUILD_DIR}/office-for-c-api.floorbundle)
elseif(FUZZER STREQUAL "fuzz_ipin_log")
    file(GLOB files ${SOURCE_DIR}/tests/data/logs/ipin*)
    file(COPY ${files} DESTINATION ${seeds})
elseif(FUZZER STREQUAL "fuzz_native_log")
    file(GLOB files ${SOURCE_DIR}/tests/data/logs/native*)
    file(COPY ${files} DESTINATION ${seeds})
elseif(FUZZER STREQUAL "fuzz_ilc_walk")
    file(GLOB_RECURSE files ${SOURCE_DIR}/tests/data/ilc/*/path_data_files/*.txt)
    file(COPY ${files} DESTINATION ${seeds})
elseif(FUZZER STREQUAL "fuzz_floorplan")
    # The samples, the broken-file corpus, and the floorplans that once broke the build.
    file(GLOB files ${SOURCE_DIR}/samples/*/*.floorplan.json ${SOURCE_DIR}/tests/data/errors/*
                    ${SOURCE_DIR}/tests/data/regressions/*.floorplan.json)
    file(COPY ${files} DESTINATION ${seeds})
    set(max_len 300000)
elseif(FUZZER STREQUAL "fuzz_geojson")
    # The GeoJSON fixtures, and the IMDF folder's files gathered into one FeatureCollection.
    file(GLOB files ${SOURCE_DIR}/tests/data/geojson/*.geojson)
    file(COPY ${files} DESTINATION ${seeds})
    # Strings, not lists: JSON text may hold ';' and brackets, which CMake lists would split on.
    set(joined "")
    file(GLOB imdf_files ${SOURCE_DIR}/tests/data/geojson/imdf-venue/*.geojson)
    foreach(imdf_file IN LISTS imdf_files)
        file(READ ${imdf_file} text)
        string(JSON count LENGTH "${text}" features)
        if(count GREATER 0)
            math(EXPR last "${count} - 1")
            foreach(index RANGE ${last})
                string(JSON feature GET "${text}" features ${index})
                if(NOT joined STREQUAL "")
                    string(APPEND joined ",\n")
                endif()
                string(APPEND joined "${feature}")
            endforeach()
        endif()
    endforeach()
    file(WRITE ${seeds}/imdf-venue.geojson "{\"type\": \"FeatureCollection\", \"features\": [\n${joined}\n]}\n")
elseif(FUZZER STREQUAL "fuzz_ilc_layout")
    # Each ILC fixture site as the target reads it (libfloor/fuzz/fuzz_ilc_layout.cpp): its floor
    # folders' geojson_map.json and floor_info.json, separated by the byte 0x1e.
    string(ASCII 30 separator)
    file(GLOB sites LIST_DIRECTORIES true ${SOURCE_DIR}/tests/data/ilc/*)
    foreach(site IN LISTS sites)
        if(NOT IS_DIRECTORY ${site})
            continue()
        endif()
        file(GLOB floors LIST_DIRECTORIES true ${site}/*)
        set(joined "")
        foreach(floor IN LISTS floors)
            if(EXISTS ${floor}/geojson_map.json)
                file(READ ${floor}/geojson_map.json map)
                set(info "")
                if(EXISTS ${floor}/floor_info.json)
                    file(READ ${floor}/floor_info.json info)
                endif()
                if(NOT joined STREQUAL "")
                    string(APPEND joined "${separator}")
                endif()
                string(APPEND joined "${map}${separator}${info}")
            endif()
        endforeach()
        get_filename_component(site_name ${site} NAME)
        file(WRITE ${seeds}/${site_name}.ilc "${joined}")
    endforeach()
else()
    message(FATAL_ERROR "run_fuzz.cmake knows no seeds for ${FUZZER}")
endif()
set(regressions ${SOURCE_DIR}/tests/data/regressions/fuzz/${input_kind})
set(seed_dirs ${seeds})
if(IS_DIRECTORY ${regressions})
    list(APPEND seed_dirs ${regressions})
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -E env ${environment}
                        ${BUILD_DIR}/bin/${FUZZER} ${corpus} ${seed_dirs}
                        -max_total_time=${SECONDS} -max_len=${max_len} -rss_limit_mb=2048 -timeout=10
                        -artifact_prefix=${artifacts}/ -print_final_stats=1
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "Done [0-9]+ runs in [0-9]+ second" done "${err}")
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" units "${err}")
string(REGEX MATCH "cov: [0-9]+ ft: [0-9]+" coverage "${err}")
message("${FUZZER}: ${done}(s); ${units}; ${coverage}; exit ${code}")
if(NOT code EQUAL 0)
    message(FATAL_ERROR "${FUZZER} found a problem (exit ${code}); reproducer in ${artifacts}/\n${err}")
endif()
