floor_add_benchmark(bench_wifi_predict
    SOURCES bench_wifi_predict.cpp
    LIBS libfloor::wifi libfloor::generate)

# Fitting on the real mall data (skips when ../shared/data is absent).
floor_add_benchmark(bench_wifi_fit_real
    SOURCES bench_wifi_fit_real.cpp
    LIBS libfloor::wifi libfloor::import)
