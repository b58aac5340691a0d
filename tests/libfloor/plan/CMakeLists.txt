floor_add_test(test_plan
    SOURCES test_accuracy_map.cpp test_device_placement.cpp test_survey_plan.cpp
    LIBS libfloor::plan libfloor::bundle libfloor::io libfloor::validate libfloor::runtime)
# Against simulated walks localized by the runtime's filter (about 8 s of CPU).
floor_add_test(test_plan_validation
    SOURCES test_accuracy_validation.cpp
    LIBS libfloor::plan libfloor::bundle libfloor::io libfloor::generate libfloor::runtime libfloor::runtime_tools)
