# mapcompiler: unit tests of the command layer (in-process) and golden command-line cases.
floor_add_test(test_mapcompiler
    SOURCES test_output.cpp test_relative_paths.cpp test_application.cpp test_output_structure.cpp
    LIBS floor_mapcompiler)

# One test per folder in cases/ (see run_case.cmake for what a case holds).
file(GLOB case_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*)
foreach(case_dir ${case_dirs})
    if(NOT EXISTS ${case_dir}/args)
        continue()
    endif()
    get_filename_component(case ${case_dir} NAME)
    add_test(NAME mapcompiler.${case}
        COMMAND ${CMAKE_COMMAND}
            -DMAPCOMPILER=$<TARGET_FILE:mapcompiler>
            -DCASE_DIR=${case_dir}
            -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
    set_tests_properties(mapcompiler.${case} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 120)
endforeach()

add_test(NAME mapcompiler.generate_is_deterministic
    COMMAND ${CMAKE_COMMAND}
        -DMAPCOMPILER=$<TARGET_FILE:mapcompiler>
        -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/generate_is_deterministic
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_deterministic.cmake)
set_tests_properties(mapcompiler.generate_is_deterministic PROPERTIES TIMEOUT 300)

# The samples' bundles: the same bytes on every run, and the recorded SHA-256 (see the script).
add_test(NAME mapcompiler.bundle_hashes
    COMMAND ${CMAKE_COMMAND}
        -DMAPCOMPILER=$<TARGET_FILE:mapcompiler>
        -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
        -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/bundle_hashes
        -DHASH_FILE=${FLOOR_SOURCE_DIR}/tests/data/bundle-hashes.txt
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bundle_hashes.cmake)
set_tests_properties(mapcompiler.bundle_hashes PROPERTIES TIMEOUT 300)

# --timeout and --max-memory stop build, plan and info --nav with exit code 6 and no output.
add_test(NAME mapcompiler.resource_limits
    COMMAND ${CMAKE_COMMAND}
        -DMAPCOMPILER=$<TARGET_FILE:mapcompiler>
        -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
        -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/resource_limits
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_resource_limits.cmake)
set_tests_properties(mapcompiler.resource_limits PROPERTIES TIMEOUT 120)
