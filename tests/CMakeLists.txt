if(FLOOR_GTEST_SOURCE_DIR)
    # Built here with this build's flags (the installed libgtest.a is for the host's 64-bit ABI).
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
    add_subdirectory(${FLOOR_GTEST_SOURCE_DIR} ${PROJECT_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
else()
    find_package(GTest 1.10 REQUIRED)
endif()
include(GoogleTest)

# Where tests find the repository's files and the optional real data beside the checkout.
set(FLOOR_SOURCE_DIR ${PROJECT_SOURCE_DIR})
get_filename_component(FLOOR_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)

# floor_add_test(NAME SOURCES... LIBS targets...)
function(floor_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_features(${name} PRIVATE cxx_std_20)
    target_compile_definitions(${name} PRIVATE
        FLOOR_SOURCE_DIR="${FLOOR_SOURCE_DIR}"
        FLOOR_SHARED_DIR="${FLOOR_SHARED_DIR}"
        FLOOR_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

if(FLOOR_RUNTIME_ONLY)
    add_subdirectory(runtime)
else()
    foreach(dir libfloor/model libfloor/io libfloor/validate libfloor/import libfloor/generate
                libfloor/geometry libfloor/wifi libfloor/bundle libfloor/export libfloor/nav mapcompiler runtime docs)
        add_subdirectory(${dir})
    endforeach()
endif()

# The Python module's tests exist only when the module is built (pybind11 and NumPy found).
if(TARGET floor_python)
    add_subdirectory(python)
endif()

# The editor's tests exist only when the editor is built (Qt 6 found).
if(TARGET floor_editor_core)
    add_subdirectory(editor)
endif()
