floor_add_test(test_wifi
    SOURCES test_obstacles.cpp test_fitting.cpp test_fit_report.cpp
            test_synthetic_fit.cpp test_interpolation.cpp test_access_point_discovery.cpp
    LIBS libfloor::wifi libfloor::generate libfloor::io libfloor::nav)

# What runs on TBB's workers (predictions, the residual kriging, the fit's progress and stop),
# with nothing but the Wi-Fi component. Not run under ThreadSanitizer: Debian's libtbb is not
# instrumented, so TSan cannot see TBB's hand-offs and reports every loop (scripts/test-threads.sh).
floor_add_test(test_wifi_parallel
    SOURCES test_precompute_heatmap.cpp test_residual_kriging.cpp test_parallel_fit.cpp
    LIBS libfloor::wifi)

# On the real survey beside the checkout (skips when ../shared/data/msilc-site1 is absent).
floor_add_test(test_wifi_real_data
    SOURCES test_wifi_real_data.cpp
    LIBS libfloor::wifi libfloor::import)
