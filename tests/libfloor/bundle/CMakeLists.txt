floor_add_test(test_bundle
    SOURCES test_bundle_container.cpp
    LIBS libfloor::bundle libfloor::runtime)
