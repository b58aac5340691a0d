# runtime: the phone-side library. Apache-2.0, C++ standard library only (no libfloor, no
# third-party code), so that it can be built into an app on its own.

add_library(floor_runtime STATIC
    src/bundle_reader.cpp
    src/crc32.cpp
    src/ilc_walk_reader.cpp
    src/status.cpp)
add_library(libfloor::runtime ALIAS floor_runtime)
target_include_directories(floor_runtime PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_include_directories(floor_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
floor_target(floor_runtime)
