floor_add_test(test_import
    SOURCES test_ilc_layout_import.cpp test_ilc_walk_import.cpp test_ilc_site1.cpp
    LIBS libfloor::import libfloor::validate libfloor::runtime)
