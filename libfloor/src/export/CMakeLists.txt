# Mesh export (glTF 2.0, OBJ) through assimp, and 2D SVG plans. assimp stays in assimp_writer.cpp.
find_package(assimp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(UUID REQUIRED IMPORTED_TARGET uuid)  # UUIDv5 ids in the IMDF export

floor_component(export
    SOURCES
        assimp_writer.cpp
        display_palette.cpp
        export_scene.cpp
        floor_svg.cpp
        imdf_export.cpp
        mesh_export.cpp
        plan_symbols.cpp
    DEPENDS libfloor::model libfloor::geometry
    PRIVATE_DEPENDS libfloor::io assimp::assimp nlohmann_json::nlohmann_json PkgConfig::UUID)
