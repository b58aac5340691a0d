cmake_minimum_required(VERSION 3.25)

project(libfloor
    VERSION 0.1.0
    DESCRIPTION "Smartphone 3D indoor localization and navigation: map compiler, runtime, editor"
    LANGUAGES CXX)

# Options carry the FLOOR_ prefix.
option(FLOOR_BUILD_TESTS "Build the GoogleTest/QTest suites" ON)
option(FLOOR_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(FLOOR_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(FLOOR_WARNINGS_AS_ERRORS "Treat warnings in our own code as errors" OFF)
set(FLOOR_BUILD_EDITOR "AUTO" CACHE STRING "Build the Qt 6 editor: ON, OFF or AUTO (when Qt 6 is found)")
set_property(CACHE FLOOR_BUILD_EDITOR PROPERTY STRINGS AUTO ON OFF)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FloorWarnings)

# The runtime first: it must build with nothing but the standard library.
add_subdirectory(runtime)
add_subdirectory(libfloor)
add_subdirectory(mapcompiler)

if(NOT FLOOR_BUILD_EDITOR STREQUAL "OFF")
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

if(FLOOR_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

if(FLOOR_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
    add_subdirectory(benchmarks)
endif()
