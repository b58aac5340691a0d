find_package(nlohmann_json 3.10 REQUIRED)  # to write the GeoJSON test inputs
floor_add_test(test_import
    SOURCES test_ilc_layout_import.cpp test_ilc_walk_import.cpp test_ilc_site1.cpp test_geojson_import.cpp
    LIBS libfloor::import libfloor::io libfloor::validate libfloor::runtime nlohmann_json::nlohmann_json)
