floor_add_test(test_bundle
    SOURCES test_bundle_container.cpp
    LIBS libfloor::bundle libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_map_build
    SOURCES test_map_build.cpp test_map_build_cancel.cpp test_map_build_empiric.cpp test_map_build_limits.cpp
    LIBS libfloor::bundle libfloor::io libfloor::nav libfloor::wifi libfloor::generate libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_map_bundle_damage
    SOURCES test_map_bundle_damage.cpp
    LIBS libfloor::bundle libfloor::io libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_prediction_chunk
    SOURCES test_prediction_chunk.cpp
    LIBS libfloor::bundle libfloor::io libfloor::runtime libfloor::runtime_tools)
find_package(nlohmann_json 3.10 REQUIRED)  # to mutate the samples
floor_add_test(test_mutated_samples
    SOURCES test_mutated_samples.cpp
    LIBS libfloor::bundle libfloor::io libfloor::nav libfloor::validate nlohmann_json::nlohmann_json)
# The editor's build worker without the GUI (not under ThreadSanitizer: it links the CGAL-heavy
# nav and bundle components, too slow to build instrumented; see scripts/test-threads.sh).
floor_add_test(test_map_build_worker
    SOURCES test_map_build_worker.cpp
    LIBS libfloor::bundle libfloor::generate)
