find_package(GTest 1.10 REQUIRED)
include(GoogleTest)

# Where tests find the repository's files and the optional real data beside the checkout.
set(FLOOR_SOURCE_DIR ${PROJECT_SOURCE_DIR})
get_filename_component(FLOOR_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)

# The mapcompiler that tests which must not build libfloor themselves (the "threads" label under
# ThreadSanitizer) make their bundles with; empty: this tree's.
set(FLOOR_TEST_MAPCOMPILER "" CACHE FILEPATH "mapcompiler for the thread tests' bundles (empty: this tree's)")
if(NOT FLOOR_TEST_MAPCOMPILER)
    set(FLOOR_TEST_MAPCOMPILER $<TARGET_FILE:mapcompiler>)
endif()

# floor_add_test(NAME SOURCES... LIBS targets... [LABELS labels...])
function(floor_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_features(${name} PRIVATE cxx_std_20)
    target_compile_definitions(${name} PRIVATE
        FLOOR_SOURCE_DIR="${FLOOR_SOURCE_DIR}"
        FLOOR_SHARED_DIR="${FLOOR_SHARED_DIR}"
        FLOOR_BINARY_DIR="${PROJECT_BINARY_DIR}")
    set(properties TIMEOUT 300)
    if(ARG_LABELS)
        list(APPEND properties LABELS "${ARG_LABELS}")
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

foreach(dir libfloor/model libfloor/io libfloor/validate libfloor/import libfloor/generate
            libfloor/geometry libfloor/wifi libfloor/bundle libfloor/export libfloor/nav mapcompiler runtime docs)
    add_subdirectory(${dir})
endforeach()

# The editor's tests exist only when the editor is built (Qt 6 found).
if(TARGET floor_editor_core)
    add_subdirectory(editor)
endif()
