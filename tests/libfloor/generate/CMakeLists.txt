floor_add_test(test_generate
    SOURCES test_seeded_random.cpp test_building_generator.cpp test_survey.cpp
    LIBS libfloor::generate)

# The samples are read through the source format, and checked by the validator once it exists.
if(TARGET floor_io)
    floor_add_test(test_samples
        SOURCES test_samples.cpp
        LIBS libfloor::generate libfloor::io $<$<TARGET_EXISTS:floor_validate>:libfloor::validate>)
    target_compile_definitions(test_samples PRIVATE
        FLOOR_HAVE_VALIDATE=$<IF:$<TARGET_EXISTS:floor_validate>,1,0>)
endif()
