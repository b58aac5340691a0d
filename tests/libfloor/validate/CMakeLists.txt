floor_add_test(test_validate
    SOURCES
        test_validate_ids_floors.cpp
        test_validate_walls.cpp
        test_validate_stairs_elevators.cpp
        test_validate_radio.cpp
        test_validate_measurements.cpp
        test_validate_robustness.cpp
        test_validate_ranges.cpp
        test_input_limits.cpp
    LIBS libfloor::validate)

# The broken-file corpus goes through the reader first.
floor_add_test(test_error_corpus
    SOURCES test_error_corpus.cpp
    LIBS libfloor::io libfloor::validate)
