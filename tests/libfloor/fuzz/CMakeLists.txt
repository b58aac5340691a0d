# libfloor's libFuzzer targets (libfloor/fuzz) under ASan + UBSan for a bounded time each, in their
# own build of only the libraries they link, instrumented (one fixture builds them all; it
# compiles CGAL code with clang, the costliest step: docs/fuzzing.md gives its cold cost). Skipped
# without clang. tests/run_fuzz.cmake does the work.
set(fuzz_build_dir ${PROJECT_BINARY_DIR}/fuzz-libfloor)
add_test(NAME libfloor.fuzz_build
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${FLOOR_SOURCE_DIR} -DBUILD_DIR=${fuzz_build_dir} -DBUILD_ONLY=ON
        -DSUITE=libfloor -P ${FLOOR_SOURCE_DIR}/tests/run_fuzz.cmake)
set_tests_properties(libfloor.fuzz_build PROPERTIES FIXTURES_SETUP libfloor_fuzzers SKIP_REGULAR_EXPRESSION "SKIPPED:"
                     TIMEOUT 1800)
foreach(fuzzer fuzz_floorplan fuzz_geojson fuzz_ilc_layout)
    add_test(NAME libfloor.${fuzzer}
        COMMAND ${CMAKE_COMMAND}
            -DSOURCE_DIR=${FLOOR_SOURCE_DIR}
            -DBUILD_DIR=${fuzz_build_dir}
            -DSUITE=libfloor
            -DFUZZER=${fuzzer}
            -DSECONDS=30
            -P ${FLOOR_SOURCE_DIR}/tests/run_fuzz.cmake)
    set_tests_properties(libfloor.${fuzzer} PROPERTIES FIXTURES_REQUIRED libfloor_fuzzers
                         SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 600)
endforeach()
