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
    DEPENDS libfloor::model libfloor::runtime_tools
    PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
