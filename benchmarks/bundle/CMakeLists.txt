floor_add_benchmark(bench_bundle
    SOURCES bench_bundle.cpp
    LIBS libfloor::bundle libfloor::io libfloor::generate libfloor::runtime)
