find_package(nlohmann_json 3.10 REQUIRED)  # to write the GeoJSON test inputs
find_package(EXPAT REQUIRED)  # libosmium, to write the PBF fixture
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_package(Threads REQUIRED)
floor_add_test(test_import
    SOURCES test_ilc_layout_import.cpp test_ilc_schemas.cpp test_ilc_walk_import.cpp test_ilc_site1.cpp test_geojson_import.cpp
        test_geojson_crs.cpp test_geojson_mapping.cpp test_bar_polygons.cpp
        test_floor_elevation_names.cpp test_vertex_snapping.cpp test_importers_validate.cpp
        test_osm_import.cpp test_imdf_round_trip.cpp test_indoorgml_import.cpp test_dxf_import.cpp test_dxf_lines.cpp
    LIBS libfloor::import libfloor::export libfloor::io libfloor::validate libfloor::runtime libfloor::runtime_tools libfloor::nav
        libfloor::bundle nlohmann_json::nlohmann_json
        EXPAT::EXPAT ZLIB::ZLIB BZip2::BZip2 Threads::Threads)  # libosmium writes the PBF fixture
# The floor-name parser and the vertex snapper are internal to the component; their tests reach
# into the sources.
target_include_directories(test_import PRIVATE ${FLOOR_SOURCE_DIR}/libfloor/src/import)
target_include_directories(test_import SYSTEM PRIVATE ${OSMIUM_INCLUDE_DIR} ${PROTOZERO_INCLUDE_DIR})
