floor_add_test(test_wifi
    SOURCES test_obstacles.cpp test_fitting.cpp test_fit_report.cpp test_precompute_heatmap.cpp
    LIBS libfloor::wifi)
