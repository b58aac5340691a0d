# The libFuzzer target for MapBundle::open, built by clang with AddressSanitizer.
#
# Two ways in:
# - standalone, runtime only (what the CTest runtime.fuzz_map_bundle does, in a few seconds):
#     cmake -S runtime/fuzz -B build/default/fuzz-runtime -G Ninja -DCMAKE_CXX_COMPILER=clang++
# - as part of the whole tree with the "fuzz" preset (FLOOR_BUILD_FUZZERS=ON).
# Either way the runtime's sources are compiled a second time, instrumented, into the fuzzer.
cmake_minimum_required(VERSION 3.25)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
    project(floor_runtime_fuzz LANGUAGES CXX)
    if(NOT CMAKE_BUILD_TYPE)
        set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
    endif()
    set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
    list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/../../cmake)
    include(FloorWarnings)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. runtime EXCLUDE_FROM_ALL)
endif()

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "the fuzz target needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

find_package(Threads REQUIRED)
get_target_property(listed_sources floor_runtime SOURCES)
get_target_property(runtime_dir floor_runtime SOURCE_DIR)
set(runtime_sources "")
foreach(source IN LISTS listed_sources)
    if(IS_ABSOLUTE ${source})
        list(APPEND runtime_sources ${source})
    else()
        list(APPEND runtime_sources ${runtime_dir}/${source})
    endif()
endforeach()

add_executable(fuzz_map_bundle fuzz_map_bundle.cpp ${runtime_sources})
target_include_directories(fuzz_map_bundle PRIVATE ${runtime_dir}/include ${runtime_dir}/src)
target_compile_features(fuzz_map_bundle PRIVATE cxx_std_20)
target_compile_options(fuzz_map_bundle PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer)
target_link_options(fuzz_map_bundle PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_map_bundle PRIVATE Threads::Threads)
