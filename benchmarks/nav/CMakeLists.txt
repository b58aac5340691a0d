floor_add_benchmark(bench_nav_mesh
    SOURCES bench_nav_mesh.cpp
    LIBS libfloor::nav libfloor::io libfloor::generate libfloor::runtime)
floor_add_benchmark(bench_nav_grid SOURCES bench_nav_grid.cpp LIBS libfloor::nav libfloor::io libfloor::generate)
floor_add_benchmark(bench_floor_limits SOURCES bench_floor_limits.cpp LIBS libfloor::bundle libfloor::nav libfloor::io libfloor::validate)
