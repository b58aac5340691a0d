if(FLOOR_GTEST_SOURCE_DIR)
    # Built here with this build's flags (the installed libgtest.a is for the host's 64-bit ABI).
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
    add_subdirectory(${FLOOR_GTEST_SOURCE_DIR} ${PROJECT_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
else()
    find_package(GTest 1.10 REQUIRED)
endif()
include(GoogleTest)

# A 32-bit build's test programs run natively where the kernel runs 32-bit x86 programs, and
# under qemu-user's qemu-i386 where it does not (ia32_emulation off, as on CI's machines).
if(CMAKE_SIZEOF_VOID_P EQUAL 4 AND NOT CMAKE_CROSSCOMPILING_EMULATOR)
    set(native_check ${PROJECT_BINARY_DIR}/native-run-check)
    file(WRITE ${native_check}/main.cpp "int main() { return 0; }\n")
    try_run(floor_native_run floor_native_compile ${native_check}/build ${native_check}/main.cpp)
    if(NOT floor_native_compile)
        message(FATAL_ERROR "The compiler cannot link a ${CMAKE_SIZEOF_VOID_P}-byte-pointer program (for -m32: Debian g++-multilib)")
    endif()
    if(NOT floor_native_run EQUAL 0)
        find_program(FLOOR_QEMU_I386 qemu-i386)
        if(NOT FLOOR_QEMU_I386)
            message(FATAL_ERROR "This kernel does not run 32-bit x86 programs and qemu-i386 (Debian qemu-user) is not installed")
        endif()
        set(CMAKE_CROSSCOMPILING_EMULATOR ${FLOOR_QEMU_I386})
        message(STATUS "32-bit test programs run under ${FLOOR_QEMU_I386} (this kernel does not run them)")
    endif()
endif()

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

if(FLOOR_RUNTIME_ONLY)
    add_subdirectory(runtime)
else()
    foreach(dir libfloor/model libfloor/io libfloor/validate libfloor/import libfloor/generate
                libfloor/geometry libfloor/wifi libfloor/bundle libfloor/export libfloor/nav libfloor/plan libfloor/fuzz mapcompiler runtime docs)
        add_subdirectory(${dir})
    endforeach()
    add_test(NAME libfloor.component_includes
             COMMAND ${CMAKE_COMMAND} -DLINKS=${PROJECT_BINARY_DIR}/libfloor_component_links.cmake
                     -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/libfloor/component_includes.cmake)
endif()

# The Python module's tests exist only when the module is built (pybind11 and NumPy found).
if(TARGET floor_python)
    add_subdirectory(python)
endif()

# The browser viewer (web/) in headless Chromium against floor-localize replay; it says SKIPPED
# without the WebAssembly runtime (no Emscripten) or Chromium.
if(NOT FLOOR_RUNTIME_ONLY)
    add_subdirectory(web)
endif()

# The editor's tests exist only when the editor is built (Qt 6 found).
if(TARGET floor_editor_core)
    add_subdirectory(editor)
endif()
