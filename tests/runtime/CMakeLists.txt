floor_add_test(test_runtime_ilc_walk_reader
    SOURCES test_ilc_walk_reader.cpp
    LIBS libfloor::runtime)
floor_add_test(test_runtime_nav_grid SOURCES test_nav_grid.cpp LIBS libfloor::runtime)
floor_add_test(test_runtime_sensors
    SOURCES sensors/test_sensor_biquad.cpp sensors/test_sensor_resampler.cpp sensors/test_sensor_step_detector.cpp
            sensors/test_sensor_turn_detector.cpp sensors/test_sensor_barometer.cpp sensors/test_sensor_activity.cpp
            sensors/test_sensor_ecompass.cpp sensors/test_sensor_radio.cpp
    LIBS libfloor::runtime)
floor_add_test(test_runtime_sensor_logs
    SOURCES sensors/test_log_readers.cpp sensors/test_sensor_pdr_real_walks.cpp
    LIBS libfloor::runtime)
floor_add_test(test_runtime_nav_mesh SOURCES test_nav_mesh_locator.cpp LIBS libfloor::runtime)
