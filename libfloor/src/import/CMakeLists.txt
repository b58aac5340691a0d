floor_component(import
    SOURCES
        ilc_floor_elevation.cpp
        ilc_layout_import.cpp
        ilc_walk_import.cpp
        web_mercator.cpp
    DEPENDS libfloor::model
    PRIVATE_DEPENDS nlohmann_json::nlohmann_json libfloor::runtime)
