# mapcompiler: the command line over libfloor. GPL-3.0-or-later.
# The commands live in a static library so that the tests can run them in-process;
# the executable is only main.cpp.

find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

set(FLOOR_MAPCOMPILER_NEEDS libfloor::model libfloor::io libfloor::validate libfloor::import libfloor::generate
    libfloor::geometry libfloor::export libfloor::nav libfloor::wifi libfloor::bundle libfloor::plan)

add_library(floor_mapcompiler STATIC
    src/application.cpp
    src/building_files.cpp
    src/building_summary.cpp
    src/bundle_summary.cpp
    src/command_build.cpp
    src/command_export.cpp
    src/command_fit_wifi.cpp
    src/command_format.cpp
    src/command_generate.cpp
    src/command_import_dxf.cpp
    src/command_import_geojson.cpp
    src/command_import_ilc.cpp
    src/wall_material_option.cpp
    src/command_import_ilc_walks.cpp
    src/command_import_indoorgml.cpp
    src/command_import_osm.cpp
    src/command_info.cpp
    src/command_plan.cpp
    src/command_survey.cpp
    src/command_validate.cpp
    src/commands.cpp
    src/navigation_summary.cpp
    src/output.cpp
    src/relative_paths.cpp
    src/resource_limits.cpp)
target_include_directories(floor_mapcompiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(floor_mapcompiler
    PUBLIC libfloor::core ${FLOOR_MAPCOMPILER_NEEDS} CLI11::CLI11 nlohmann_json::nlohmann_json)
# resource_limits.cpp replaces GMP's allocation functions (GMP cannot throw; see resource_limits.hpp).
find_library(FLOOR_GMP_LIBRARY gmp REQUIRED)
target_link_libraries(floor_mapcompiler PRIVATE ${FLOOR_GMP_LIBRARY})
target_compile_definitions(floor_mapcompiler PRIVATE FLOOR_VERSION="${PROJECT_VERSION}")
floor_target(floor_mapcompiler)

add_executable(mapcompiler src/main.cpp)
target_link_libraries(mapcompiler PRIVATE floor_mapcompiler)
floor_target(mapcompiler)
