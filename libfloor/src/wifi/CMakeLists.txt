find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)

# FLOOR_PARALLEL_STD_THREADS (the tsan preset): the loops on std::thread, see parallel_for.hpp.
if(FLOOR_PARALLEL_STD_THREADS)
    set(floor_wifi_threads Threads::Threads)
else()
    set(floor_wifi_threads TBB::tbb)
endif()

floor_component(wifi
    SOURCES
        model_kind.cpp
        obstacle_counts.cpp
        segment_grid.cpp
        floor_area.cpp
        wifi_environment.cpp
        propagation_model.cpp
        observations.cpp
        bounded_least_squares.cpp
        nelder_mead.cpp
        model_fitting.cpp
        reference_split.cpp
        fit_report.cpp
        precomputed_predictions.cpp
        survey_residuals.cpp
        residual_kriging.cpp
        interpolation_error.cpp
        heatmap_svg.cpp
    DEPENDS libfloor::model
    PRIVATE_DEPENDS Eigen3::Eigen ${floor_wifi_threads} nlohmann_json::nlohmann_json libfloor::runtime libfloor::io)
if(FLOOR_PARALLEL_STD_THREADS)
    target_compile_definitions(floor_wifi PRIVATE FLOOR_PARALLEL_STD_THREADS)
endif()
