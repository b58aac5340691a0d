floor_add_test(test_runtime_ilc_walk_reader
    SOURCES test_ilc_walk_reader.cpp
    LIBS libfloor::runtime)
