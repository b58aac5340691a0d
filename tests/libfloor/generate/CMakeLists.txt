floor_add_test(test_generate
    SOURCES test_seeded_random.cpp test_building_generator.cpp test_survey.cpp
    LIBS libfloor::generate)

# The samples are read through the source format and checked by the validator.
floor_add_test(test_samples
    SOURCES test_samples.cpp
    LIBS libfloor::generate libfloor::io libfloor::validate)
