# The mapcompiler the tests compile floorplans with: this build's, or in a runtime-only build
# (FLOOR_RUNTIME_ONLY, e.g. -m32) one built elsewhere for the host (FLOOR_HOST_MAPCOMPILER).
if(TARGET mapcompiler)
    set(floor_mapcompiler $<TARGET_FILE:mapcompiler>)
    set(floor_mapcompiler_command mapcompiler)
elseif(FLOOR_HOST_MAPCOMPILER AND EXISTS ${FLOOR_HOST_MAPCOMPILER})
    set(floor_mapcompiler ${FLOOR_HOST_MAPCOMPILER})
    set(floor_mapcompiler_command ${FLOOR_HOST_MAPCOMPILER})
else()
    # Said at configure time and again by ctest, as a skipped test, so that a run never looks
    # complete without them.
    set(reason "the runtime tests that need a compiled bundle (sample bundles, floor-localize, the C program) are not "
               "built: no mapcompiler at FLOOR_HOST_MAPCOMPILER='${FLOOR_HOST_MAPCOMPILER}' (build the default preset first)")
    message(STATUS "Runtime-only build: ${reason}")
    add_test(NAME runtime.bundle_tests_skipped COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: ${reason}")
    set_tests_properties(runtime.bundle_tests_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()

# The office and museum samples compiled (with the grid) into map bundles at build time; the
# tests open them the way an app does (localizer/sample_bundles.hpp).
if(floor_mapcompiler)
    set(sample_bundle_dir ${CMAKE_CURRENT_BINARY_DIR}/sample_bundles)
    set(sample_bundles)
    foreach(sample office museum)
        set(source ${FLOOR_SOURCE_DIR}/samples/${sample}/${sample}.floorplan.json)
        add_custom_command(OUTPUT ${sample_bundle_dir}/${sample}.floorbundle
            COMMAND ${CMAKE_COMMAND} -E make_directory ${sample_bundle_dir}
            COMMAND ${floor_mapcompiler_command} build --grid --no-timings ${source} -o ${sample_bundle_dir}/${sample}.floorbundle
            DEPENDS ${source} ${floor_mapcompiler_command}
            COMMENT "Compiling the ${sample} sample's bundle for the runtime tests"
            VERBATIM)
        list(APPEND sample_bundles ${sample_bundle_dir}/${sample}.floorbundle)
    endforeach()
    add_custom_target(runtime_sample_bundles DEPENDS ${sample_bundles})
endif()

# A test program that opens the sample bundles.
function(floor_use_sample_bundles target)
    target_compile_definitions(${target} PRIVATE FLOOR_SAMPLE_BUNDLE_DIR="${sample_bundle_dir}")
    add_dependencies(${target} runtime_sample_bundles)
endfunction()

floor_add_test(test_runtime_ilc_walk_reader
    SOURCES test_ilc_walk_reader.cpp
    LIBS libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_runtime_nav_grid SOURCES test_nav_grid.cpp LIBS libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_runtime_portable_math SOURCES test_portable_math.cpp LIBS libfloor::runtime)
floor_add_test(test_runtime_bundle_reader_alignment SOURCES test_bundle_reader_alignment.cpp LIBS libfloor::runtime)
floor_add_test(test_runtime_sensors
    SOURCES sensors/test_sensor_biquad.cpp sensors/test_sensor_resampler.cpp sensors/test_sensor_step_detector.cpp
            sensors/test_sensor_turn_detector.cpp sensors/test_sensor_barometer.cpp sensors/test_sensor_activity.cpp
            sensors/test_sensor_ecompass.cpp sensors/test_sensor_radio.cpp sensors/test_sensor_rotation_heading.cpp
    LIBS libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_runtime_sensor_logs
    SOURCES sensors/test_log_readers.cpp sensors/test_sensor_pdr_real_walks.cpp
    LIBS libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_runtime_nav_mesh SOURCES test_nav_mesh_locator.cpp LIBS libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_runtime_simulation
    SOURCES simulation/test_sim_gait.cpp simulation/test_sim_radio_world.cpp simulation/test_sim_sensors.cpp
    LIBS libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_runtime_plots
    SOURCES plots/test_number_format.cpp plots/test_svg_document.cpp plots/test_plots.cpp plots/test_decimal_text.cpp
    LIBS libfloor::runtime libfloor::runtime_tools)
# test_decimal_text.cpp compiles the runtime's private decimal_text.cpp a second time.
target_include_directories(test_runtime_plots PRIVATE ${FLOOR_SOURCE_DIR}/runtime/src)
floor_add_test(test_runtime_evaluation
    SOURCES localizer/test_walk_evaluation.cpp localizer/test_wifi_fix.cpp
    LIBS libfloor::runtime libfloor::runtime_tools)

# floor-localize's atomic output files (the helper is compiled in from the tool's sources).
floor_add_test(test_floor_localize_output
    SOURCES test_floor_localize_output.cpp ${FLOOR_SOURCE_DIR}/runtime/tools/floor_localize/tool_output.cpp
    LIBS libfloor::runtime libfloor::runtime_tools)
target_include_directories(test_floor_localize_output PRIVATE ${FLOOR_SOURCE_DIR}/runtime/tools/floor_localize)

if(floor_mapcompiler)
floor_add_test(test_runtime_localizer
    SOURCES localizer/test_c_api.cpp localizer/test_filter_core.cpp localizer/test_localizer_simulated.cpp
            localizer/test_rssi_offset.cpp localizer/test_floor_evidence.cpp
    LIBS libfloor::runtime libfloor::runtime_tools)
floor_use_sample_bundles(test_runtime_localizer)
floor_add_test(test_runtime_localizer_smoothing
    SOURCES localizer/test_backward_smoothing.cpp localizer/test_smoothing_transition.cpp localizer/test_track_smoothing.cpp
    LIBS libfloor::runtime libfloor::runtime_tools)
floor_use_sample_bundles(test_runtime_localizer_smoothing)

add_test(NAME runtime.floor_localize_route
    COMMAND ${CMAKE_COMMAND}
        -DFLOOR_LOCALIZE=$<TARGET_FILE:floor_localize>
        -DMAPCOMPILER=${floor_mapcompiler}
        -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
        -DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}
        -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/floor_localize_route
        -P ${CMAKE_CURRENT_SOURCE_DIR}/routing/check_floor_localize_route.cmake)

add_test(NAME runtime.floor_localize_info
    COMMAND ${CMAKE_COMMAND}
        -DFLOOR_LOCALIZE=$<TARGET_FILE:floor_localize>
        -DMAPCOMPILER=${floor_mapcompiler}
        -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
        -DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}
        -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/floor_localize_info
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_floor_localize_info.cmake)
add_test(NAME runtime.floor_localize_exit_codes
    COMMAND ${CMAKE_COMMAND}
        -DFLOOR_LOCALIZE=$<TARGET_FILE:floor_localize>
        -DMAPCOMPILER=${floor_mapcompiler}
        -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
        -DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}
        -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/floor_localize_exit_codes
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_floor_localize_exit_codes.cmake)
add_test(NAME runtime.floor_localize_simulate
    COMMAND ${CMAKE_COMMAND}
        -DFLOOR_LOCALIZE=$<TARGET_FILE:floor_localize>
        -DMAPCOMPILER=${floor_mapcompiler}
        -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
        -DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}
        -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/floor_localize_simulate
        -P ${CMAKE_CURRENT_SOURCE_DIR}/simulation/check_floor_localize_simulate.cmake)
add_test(NAME runtime.floor_localize_evaluate
    COMMAND ${CMAKE_COMMAND}
        -DFLOOR_LOCALIZE=$<TARGET_FILE:floor_localize>
        -DMAPCOMPILER=${floor_mapcompiler}
        -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
        -DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}
        -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/floor_localize_evaluate
        -P ${CMAKE_CURRENT_SOURCE_DIR}/localizer/check_floor_localize_evaluate.cmake)

# An app's use of the runtime, in C, linking libfloor::runtime alone (not the tools): builds only
# if the C API and everything under it need nothing of floor_runtime_tools.
enable_language(C)
add_executable(floor_c_app c_app/floor_c_app.c)
target_link_libraries(floor_c_app PRIVATE libfloor::runtime)
add_test(NAME runtime.c_app
    COMMAND ${CMAKE_COMMAND}
        -DC_APP=$<TARGET_FILE:floor_c_app>
        -DMAPCOMPILER=${floor_mapcompiler}
        -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
        -DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}
        -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/c_app
        -P ${CMAKE_CURRENT_SOURCE_DIR}/c_app/check_c_app.cmake)
endif()

# Tests that build their maps with libfloor in the process (not in a runtime-only build).
if(TARGET libfloor::core)
floor_add_test(test_runtime_routing
    SOURCES routing/test_router.cpp routing/test_destination_field.cpp routing/test_route_bundle.cpp
        routing/test_route_search_graph.cpp
    LIBS libfloor::bundle libfloor::nav libfloor::io libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_runtime_localizer_real
    SOURCES localizer/test_localizer_real_ilc.cpp
    LIBS libfloor::core libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_runtime_simulation_bundle
    SOURCES simulation/test_sim_bundle.cpp
    LIBS libfloor::bundle libfloor::io libfloor::runtime libfloor::runtime_tools)

# Worker threads; the tests labelled "threads" are what scripts/test.sh also runs under
# ThreadSanitizer, in a build of the runtime and libfloor's Wi-Fi component alone. Their bundle is made by FLOOR_TEST_MAPCOMPILER (tests/CMakeLists.txt).
set(threads_data_dir ${CMAKE_CURRENT_BINARY_DIR}/out/threads)
file(MAKE_DIRECTORY ${threads_data_dir})
add_test(NAME runtime.threads_bundle
    COMMAND ${FLOOR_TEST_MAPCOMPILER} build ${FLOOR_SOURCE_DIR}/samples/office/office.floorplan.json
            -o ${threads_data_dir}/office.floorbundle --no-timings)
set_tests_properties(runtime.threads_bundle PROPERTIES FIXTURES_SETUP threads_bundle LABELS threads)
add_executable(test_runtime_threads localizer/test_localizer_threads.cpp)
target_link_libraries(test_runtime_threads PRIVATE libfloor::runtime libfloor::runtime_tools GTest::gtest GTest::gtest_main)
target_compile_features(test_runtime_threads PRIVATE cxx_std_20)
target_compile_definitions(test_runtime_threads PRIVATE FLOOR_THREADS_DATA_DIR="${threads_data_dir}")
gtest_discover_tests(test_runtime_threads DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600 LABELS threads FIXTURES_REQUIRED threads_bundle)
add_test(NAME runtime.floor_localize_evaluate_threads
    COMMAND ${CMAKE_COMMAND}
        -DFLOOR_LOCALIZE=$<TARGET_FILE:floor_localize>
        -DBUNDLE=${threads_data_dir}/office.floorbundle
        -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
        -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/floor_localize_evaluate_threads
        -P ${CMAKE_CURRENT_SOURCE_DIR}/localizer/check_floor_localize_evaluate_threads.cmake)
# Not labelled "threads": under ThreadSanitizer it costs more than 2 minutes of the CI budget.
set_tests_properties(runtime.floor_localize_evaluate_threads PROPERTIES
    FIXTURES_REQUIRED threads_bundle TIMEOUT 600)

# The runtime's libFuzzer targets (runtime/fuzz) under ASan + UBSan for a bounded time each, in
# their own small build of the runtime alone (one fixture builds them all); skipped without clang.
set(fuzz_build_dir ${PROJECT_BINARY_DIR}/fuzz-runtime)
add_test(NAME runtime.fuzz_build
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${FLOOR_SOURCE_DIR} -DBUILD_DIR=${fuzz_build_dir} -DBUILD_ONLY=ON
        -DSUITE=runtime -P ${FLOOR_SOURCE_DIR}/tests/run_fuzz.cmake)
set_tests_properties(runtime.fuzz_build PROPERTIES FIXTURES_SETUP runtime_fuzzers SKIP_REGULAR_EXPRESSION "SKIPPED:"
                     TIMEOUT 1200)
foreach(fuzzer fuzz_map_bundle fuzz_ipin_log fuzz_native_log fuzz_ilc_walk fuzz_c_api)
    add_test(NAME runtime.${fuzzer}
        COMMAND ${CMAKE_COMMAND}
            -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
            -DBUILD_DIR=${fuzz_build_dir}
            -DSUITE=runtime
            -DFUZZER=${fuzzer}
            -DMAPCOMPILER=${floor_mapcompiler}
            -DSECONDS=30
            -P ${FLOOR_SOURCE_DIR}/tests/run_fuzz.cmake)
    set_tests_properties(runtime.${fuzzer} PROPERTIES FIXTURES_REQUIRED runtime_fuzzers
                         SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 600)
endforeach()
endif()
