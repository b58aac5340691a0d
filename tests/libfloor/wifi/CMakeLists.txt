floor_add_test(test_wifi
    SOURCES test_obstacles.cpp test_fitting.cpp test_fit_report.cpp
            test_synthetic_fit.cpp test_interpolation.cpp test_access_point_discovery.cpp
    LIBS libfloor::wifi libfloor::generate libfloor::io libfloor::nav)

# The Wi-Fi component's parallel loops (predictions, the interpolation error, the residual
# kriging, the fit's progress and stop), with nothing but the Wi-Fi component and no CGAL.
# Labelled "threads": scripts/test-threads.sh also runs it under ThreadSanitizer, where the loops
# run on std::thread (FLOOR_PARALLEL_STD_THREADS, libfloor/src/wifi/parallel_for.hpp).
floor_add_test(test_wifi_parallel
    SOURCES test_precompute_heatmap.cpp test_residual_kriging.cpp test_parallel_fit.cpp
    LIBS libfloor::wifi
    LABELS threads)

# On the real survey beside the checkout (skips when ../shared/data/msilc-site1 is absent).
floor_add_test(test_wifi_real_data
    SOURCES test_wifi_real_data.cpp
    LIBS libfloor::wifi libfloor::import)
