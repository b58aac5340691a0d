floor_add_benchmark(bench_editor_open
    SOURCES bench_editor_open.cpp
    LIBS floor_editor_gui)
