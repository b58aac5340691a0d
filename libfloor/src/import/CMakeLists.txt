find_package(CGAL REQUIRED)
find_package(PROJ 9 CONFIG REQUIRED)  # projected GeoJSON (EPSG codes) to WGS-84
# libosmium (header-only) reads OSM XML and PBF: it needs expat, zlib, bzip2 and threads.
find_path(OSMIUM_INCLUDE_DIR osmium/osm.hpp REQUIRED)
find_path(PROTOZERO_INCLUDE_DIR protozero/version.hpp REQUIRED)
find_package(EXPAT REQUIRED)
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_package(Threads REQUIRED)
find_package(pugixml REQUIRED)  # IndoorGML
find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)  # DXF (GPL-2.0-or-later; libfloor only, never the runtime)

floor_component(import
    SOURCES
        bar_polygons.cpp
        dxf_import.cpp
        dxf_layers.cpp
        dxf_lines.cpp
        dxf_source.cpp
        feature_mapping.cpp
        floor_walls.cpp
        generic_geojson_import.cpp
        geojson_crs.cpp
        geojson_frame.cpp
        geojson_import.cpp
        geojson_mapping.cpp
        geojson_source.cpp
        ilc_floor_elevation.cpp
        ilc_layout_import.cpp
        ilc_walk_import.cpp
        imdf_import.cpp
        indoorgml_import.cpp
        osm_import.cpp
        osm_levels.cpp
        osm_source.cpp
        ring_simplicity.cpp
        role_mapping.cpp
        vertex_snapping.cpp
        web_mercator.cpp
    DEPENDS libfloor::model
    PRIVATE_DEPENDS nlohmann_json::nlohmann_json libfloor::runtime_tools libfloor::io libfloor::validate CGAL::CGAL PROJ::proj
        EXPAT::EXPAT ZLIB::ZLIB BZip2::BZip2 Threads::Threads pugixml::pugixml
        PkgConfig::DXFLIB)
target_include_directories(floor_import SYSTEM PRIVATE ${OSMIUM_INCLUDE_DIR} ${PROTOZERO_INCLUDE_DIR})
