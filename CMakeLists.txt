cmake_minimum_required(VERSION 3.25)

project(libfloor
    VERSION 0.1.0
    DESCRIPTION "Smartphone 3D indoor localization and navigation: map compiler, runtime, editor"
    LANGUAGES CXX)

# Options carry the FLOOR_ prefix.
option(FLOOR_BUILD_TESTS "Build the GoogleTest/QTest suites" ON)
option(FLOOR_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(FLOOR_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
# The tsan preset's: libfloor's Wi-Fi loops on std::thread rather than TBB, whose threads
# ThreadSanitizer cannot follow (Debian's libtbb is not instrumented).
option(FLOOR_PARALLEL_STD_THREADS "Run libfloor's Wi-Fi loops on std::thread rather than TBB (for ThreadSanitizer)" OFF)
option(FLOOR_WARNINGS_AS_ERRORS "Treat warnings in our own code as errors" OFF)
set(FLOOR_BUILD_EDITOR "AUTO" CACHE STRING "Build the Qt 6 editor: ON, OFF or AUTO (when Qt 6 is found)")
set_property(CACHE FLOOR_BUILD_EDITOR PROPERTY STRINGS AUTO ON OFF)
# The runtime alone (floor_runtime, floor_runtime_tools, floor-localize and the runtime's tests),
# e.g. for another architecture where libfloor's dependencies are not installed (preset runtime-m32).
option(FLOOR_RUNTIME_ONLY "Build only the runtime, floor-localize and the runtime's tests" OFF)
set(FLOOR_GTEST_SOURCE_DIR "" CACHE PATH
    "Build GoogleTest from this source tree (e.g. /usr/src/googletest) instead of using the installed one")
set(FLOOR_HOST_MAPCOMPILER "" CACHE FILEPATH
    "A mapcompiler built elsewhere, which a runtime-only build's tests compile the sample bundles with")
set(FLOOR_BUILD_PYTHON "AUTO" CACHE STRING "Build the Python module libfloor_rt: ON, OFF or AUTO (when FLOOR_PYTHON has pybind11 and NumPy)")
set_property(CACHE FLOOR_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
# Debian's interpreter, whose python3-numpy and python3-pytest the tests use (a python3 earlier on
# PATH, e.g. pyenv's, may have neither).
set(FLOOR_PYTHON "/usr/bin/python3" CACHE FILEPATH "The Python the module is built for and tested with")

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FloorWarnings)
include(FloorBuildSpeed)

# The runtime first: it must build with nothing but the standard library.
add_subdirectory(runtime)
# The Emscripten build of the runtime (web/CMakeLists.txt configures it): the module the browser
# viewer replays logs with.
if(EMSCRIPTEN)
    add_subdirectory(web/wasm)
endif()
if(NOT FLOOR_RUNTIME_ONLY)
    add_subdirectory(libfloor)
    add_subdirectory(mapcompiler)
endif()

if(NOT FLOOR_RUNTIME_ONLY AND NOT FLOOR_BUILD_EDITOR STREQUAL "OFF")
    # Every component the editor links (editor/CMakeLists.txt), so AUTO never half-configures it.
    find_package(Qt6 6.4 QUIET COMPONENTS Widgets OpenGLWidgets Concurrent)
    if(Qt6_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/editor/CMakeLists.txt)
        add_subdirectory(editor)
    elseif(FLOOR_BUILD_EDITOR STREQUAL "ON")
        message(FATAL_ERROR "FLOOR_BUILD_EDITOR=ON but Qt 6 (Widgets, OpenGLWidgets, Concurrent) was not found: "
                            "install qt6-base-dev and libqt6opengl6-dev (scripts/install-deps.sh)")
    else()
        message(STATUS "Qt 6 (Widgets, OpenGLWidgets, Concurrent) not found: the editor is not built "
                       "(scripts/install-deps.sh installs it)")
    endif()
endif()

if(NOT FLOOR_RUNTIME_ONLY AND NOT FLOOR_BUILD_PYTHON STREQUAL "OFF")
    execute_process(COMMAND ${FLOOR_PYTHON} -c "import numpy, pybind11; print(pybind11.get_cmake_dir())"
                    OUTPUT_VARIABLE floor_pybind11_dir RESULT_VARIABLE floor_python_found
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(floor_python_found EQUAL 0)
        set(PYBIND11_FINDPYTHON ON)
        set(Python_EXECUTABLE ${FLOOR_PYTHON})
        find_package(pybind11 CONFIG REQUIRED HINTS ${floor_pybind11_dir})
        # A Python module is a shared object: the static runtime it links must be position independent.
        set_target_properties(floor_runtime floor_runtime_tools PROPERTIES POSITION_INDEPENDENT_CODE ON)
        add_subdirectory(python)
        message(STATUS "Python module libfloor_rt: built for ${FLOOR_PYTHON}")
    elseif(FLOOR_BUILD_PYTHON STREQUAL "ON")
        message(FATAL_ERROR "FLOOR_BUILD_PYTHON=ON but ${FLOOR_PYTHON} lacks pybind11 or numpy "
                            "(Debian: python3-pybind11 python3-numpy)")
    else()
        message(STATUS "Python module libfloor_rt: not built (${FLOOR_PYTHON} lacks pybind11 or numpy)")
    endif()
endif()

if(NOT FLOOR_RUNTIME_ONLY AND NOT EMSCRIPTEN)
    add_subdirectory(web)
endif()

if(FLOOR_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

if(FLOOR_BUILD_BENCHMARKS AND NOT FLOOR_RUNTIME_ONLY AND EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
    add_subdirectory(benchmarks)
endif()
