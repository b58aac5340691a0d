# The prediction benchmark uses the generated large building (libfloor::generate).
if(TARGET libfloor::generate)
    floor_add_benchmark(bench_wifi_predict
        SOURCES bench_wifi_predict.cpp
        LIBS libfloor::wifi libfloor::generate)
endif()

# Fitting on the real mall data needs the ILC importer (libfloor::import).
if(TARGET libfloor::import)
    floor_add_benchmark(bench_wifi_fit_real
        SOURCES bench_wifi_fit_real.cpp
        LIBS libfloor::wifi libfloor::import)
endif()
