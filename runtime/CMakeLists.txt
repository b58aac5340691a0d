# runtime: the phone-side library. Apache-2.0, C++ standard library only (no libfloor, no
# third-party code), so that it can be built into an app on its own.

add_library(floor_runtime STATIC
    src/bundle_reader.cpp
    src/crc32.cpp
    src/ilc_walk_reader.cpp
    src/nav_mesh_locator.cpp
    src/nav_mesh_sampler.cpp
    src/nav_grid.cpp
    src/logs/ilc_sensor_events.cpp
    src/logs/ipin_log_reader.cpp
    src/logs/log_read_result.cpp
    src/logs/native_log.cpp
    src/logs/sensor_log_file.cpp
    src/sensors/activity_detector.cpp
    src/sensors/barometric_altimeter.cpp
    src/sensors/biquad.cpp
    src/sensors/ble_observation.cpp
    src/sensors/dead_reckoning.cpp
    src/sensors/ecompass.cpp
    src/sensors/gps_observation.cpp
    src/sensors/mac_address.cpp
    src/sensors/orientation_filter.cpp
    src/sensors/pdr_evaluation.cpp
    src/sensors/quaternion.cpp
    src/sensors/sensor_events.cpp
    src/sensors/step_detector.cpp
    src/sensors/step_length.cpp
    src/sensors/wifi_observation.cpp
    src/status.cpp)
add_library(libfloor::runtime ALIAS floor_runtime)
target_include_directories(floor_runtime PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_include_directories(floor_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
floor_target(floor_runtime)

add_subdirectory(tools/floor_localize)
