# runtime: the phone-side library. Apache-2.0, C++ standard library only (no libfloor, no
# third-party code), so that it can be built into an app on its own.

# floor_runtime: what an app links (map bundle, sensors, localizer, routing, the C API).
add_library(floor_runtime STATIC
    src/bundle_reader.cpp
    src/c_api/floor_localizer.cpp
    src/crc32.cpp
    src/decimal_text.cpp
    src/localizer/backward_smoother.cpp
    src/localizer/estimators.cpp
    src/localizer/fixed_lag_smoother.cpp
    src/localizer/localizer.cpp
    src/localizer/localizer_map.cpp
    src/localizer/motion_models.cpp
    src/localizer/observation_likelihoods.cpp
    src/localizer/parallel_runner.cpp
    src/localizer/particle_filter.cpp
    src/localizer/resampling.cpp
    src/localizer/rssi_offset.cpp
    src/localizer/smoothing_transition.cpp
    src/localizer/wifi_residuals.cpp
    src/localizer/floor_evidence.cpp
    src/map_bundle.cpp
    src/map_bundle/decode_access_points.cpp
    src/map_bundle/decode_beacons.cpp
    src/map_bundle/decode_display.cpp
    src/map_bundle/decode_metadata.cpp
    src/map_bundle/decode_nav_mesh.cpp
    src/map_bundle/decode_places.cpp
    src/map_bundle/decode_wifi_predictions.cpp
    src/map_bundle/sectioned_payload.cpp
    src/nav_grid.cpp
    src/nav_mesh_locator.cpp
    src/nav_mesh_sampler.cpp
    src/number_format.cpp
    src/portable_math.cpp
    src/routing/destination_field.cpp
    src/routing/funnel.cpp
    src/routing/grid_distance_field.cpp
    src/routing/line_walk.cpp
    src/routing/route_assembly.cpp
    src/routing/route_failure.cpp
    src/routing/route_instructions.cpp
    src/routing/route_places.cpp
    src/routing/route_profile.cpp
    src/routing/route_search.cpp
    src/routing/router.cpp
    src/routing/search_graph.cpp
    src/sensors/activity_detector.cpp
    src/sensors/barometric_altimeter.cpp
    src/sensors/biquad.cpp
    src/sensors/ble_observation.cpp
    src/sensors/dead_reckoning.cpp
    src/sensors/ecompass.cpp
    src/sensors/gps_observation.cpp
    src/sensors/mac_address.cpp
    src/sensors/orientation_filter.cpp
    src/sensors/quaternion.cpp
    src/sensors/rotation_heading.cpp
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
# The same bits on every platform (portable_math.hpp): no multiply-add fused where the source has
# two roundings. Public, because headers such as random_stream.hpp compute inline.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(floor_runtime PUBLIC -ffp-contract=off)
endif()
# The localizer runs prediction and evaluation on worker threads.
find_package(Threads REQUIRED)
target_link_libraries(floor_runtime PUBLIC Threads::Threads)

# floor_runtime_tools: what the tools and tests add on top (sensor log readers, the walk
# simulator, track evaluation, SVG plots). Same licence and rules; no app needs it.
add_library(floor_runtime_tools STATIC
    src/evaluation/pdr_evaluation.cpp
    src/evaluation/track_evaluation.cpp
    src/evaluation/truth_points.cpp
    src/evaluation/walk_evaluation.cpp
    src/evaluation/walk_replay.cpp
    src/evaluation/wifi_fix.cpp
    src/logs/ilc_sensor_events.cpp
    src/logs/ilc_walk_reader.cpp
    src/logs/ipin_log_reader.cpp
    src/logs/log_read_result.cpp
    src/logs/native_log.cpp
    src/logs/sensor_log_file.cpp
    src/plots/error_cdf_plot.cpp
    src/plots/svg_document.cpp
    src/plots/track_plot.cpp
    src/simulation/barometer_synthesis.cpp
    src/simulation/bundle_walk.cpp
    src/simulation/floor_slabs.cpp
    src/simulation/imu_synthesis.cpp
    src/simulation/magnetometer_synthesis.cpp
    src/simulation/phone_pose.cpp
    src/simulation/radio_propagation.cpp
    src/simulation/radio_synthesis.cpp
    src/simulation/radio_world.cpp
    src/simulation/simulation_scene.cpp
    src/simulation/trajectory.cpp
    src/simulation/walk_plan.cpp
    src/simulation/walk_simulator.cpp
    src/simulation/waypoint_file.cpp)
add_library(libfloor::runtime_tools ALIAS floor_runtime_tools)
target_include_directories(floor_runtime_tools PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
floor_target(floor_runtime_tools)
target_link_libraries(floor_runtime_tools PUBLIC floor_runtime)

# floor-localize needs CLI11, which an Emscripten build (web/wasm) has no copy of: there the
# runtime is the library web/wasm binds for the browser.
if(NOT EMSCRIPTEN)
    add_subdirectory(tools/floor_localize)
endif()

if(FLOOR_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()
