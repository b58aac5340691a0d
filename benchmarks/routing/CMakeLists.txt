floor_add_benchmark(bench_routing
    SOURCES bench_routing.cpp
    LIBS libfloor::bundle libfloor::nav libfloor::generate libfloor::io libfloor::runtime)
