# The particle filter: time per update and memory for 1 000 / 5 000 / 10 000 particles.
floor_add_benchmark(bench_localizer
    SOURCES bench_localizer.cpp
    LIBS libfloor::bundle libfloor::generate libfloor::runtime)
