floor_component(io
    SOURCES
        atomic_file.cpp
        edit_distance.cpp
        floorplan_json.cpp
        floorplan_reader.cpp
        floorplan_writer.cpp
        json_document.cpp
        migrations.cpp
        number_format.cpp
        svg_document.cpp
    DEPENDS libfloor::model
    PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
