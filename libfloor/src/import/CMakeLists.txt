find_package(CGAL REQUIRED)

floor_component(import
    SOURCES
        floor_walls.cpp
        generic_geojson_import.cpp
        geojson_frame.cpp
        geojson_import.cpp
        geojson_mapping.cpp
        geojson_source.cpp
        ilc_floor_elevation.cpp
        ilc_layout_import.cpp
        ilc_walk_import.cpp
        imdf_import.cpp
        ring_simplicity.cpp
        web_mercator.cpp
    DEPENDS libfloor::model
    PRIVATE_DEPENDS nlohmann_json::nlohmann_json libfloor::runtime libfloor::io CGAL::CGAL)
