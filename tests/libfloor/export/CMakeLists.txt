find_package(nlohmann_json 3.10 REQUIRED)  # to read back the glTF JSON

floor_add_test(test_export
    SOURCES export_test_support.cpp test_floor_svg.cpp test_mesh_export.cpp
    LIBS libfloor::export nlohmann_json::nlohmann_json)

# Exports of the samples and of a generated building, checked with the Khronos glTF validator
# (Node.js). A fixture installs the validator first; without Node.js that fixture fails and says so.
find_program(FLOOR_NODE_EXECUTABLE node)
find_program(FLOOR_NPM_EXECUTABLE npm)
set(validator_tools ${FLOOR_SOURCE_DIR}/tests/tools)
add_test(NAME export.install_gltf_validator
         COMMAND ${CMAKE_COMMAND} -DNODE=${FLOOR_NODE_EXECUTABLE} -DNPM=${FLOOR_NPM_EXECUTABLE}
                 -DTOOLS_DIR=${validator_tools} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_gltf_validator.cmake)
set_tests_properties(export.install_gltf_validator PROPERTIES FIXTURES_SETUP gltf_validator TIMEOUT 600)

add_executable(test_export_samples export_test_support.cpp test_export_samples.cpp)
target_link_libraries(test_export_samples PRIVATE libfloor::export libfloor::geometry libfloor::io
                      libfloor::generate GTest::gtest GTest::gtest_main)
target_compile_features(test_export_samples PRIVATE cxx_std_20)
target_compile_definitions(test_export_samples PRIVATE
    FLOOR_SOURCE_DIR="${FLOOR_SOURCE_DIR}"
    FLOOR_SHARED_DIR="${FLOOR_SHARED_DIR}"
    FLOOR_BINARY_DIR="${PROJECT_BINARY_DIR}"
    FLOOR_NODE_EXECUTABLE="$<$<BOOL:${FLOOR_NODE_EXECUTABLE}>:${FLOOR_NODE_EXECUTABLE}>"
    FLOOR_GLTF_VALIDATOR="${validator_tools}/validate-gltf.js")
gtest_discover_tests(test_export_samples DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED gltf_validator)
