# The migration test edits JSON documents directly.
find_package(nlohmann_json 3.10 REQUIRED)

floor_add_test(test_io
    SOURCES
        full_building.cpp
        test_atomic_file.cpp
        test_floorplan_errors.cpp
        test_floorplan_round_trip.cpp
        test_floorplan_samples.cpp
        test_floorplan_schema.cpp
        test_migrations.cpp
        test_number_format.cpp
    LIBS libfloor::io nlohmann_json::nlohmann_json)
# The migration test drives the internal runner with a test-only step.
target_include_directories(test_io PRIVATE ${FLOOR_SOURCE_DIR}/libfloor/src)
