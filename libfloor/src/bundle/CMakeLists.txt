floor_component(bundle
    SOURCES
        bundle_writer.cpp
        chunk_access_points.cpp
        chunk_beacons_places.cpp
        chunk_display.cpp
        chunk_metadata.cpp
        chunk_nav_grid.cpp
        chunk_nav_mesh.cpp
        chunk_wifi_sigma.cpp
        map_build.cpp
        model_3d_chunk.cpp
        prediction_chunk.cpp
        sectioned_payload_writer.cpp
        wifi_stage.cpp
    DEPENDS libfloor::model libfloor::nav libfloor::runtime libfloor::wifi
    PRIVATE_DEPENDS libfloor::validate libfloor::geometry libfloor::export libfloor::io)
target_compile_definitions(floor_bundle PRIVATE FLOOR_VERSION="${PROJECT_VERSION}")
