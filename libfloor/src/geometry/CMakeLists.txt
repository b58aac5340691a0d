find_package(CGAL REQUIRED)

floor_component(geometry
    SOURCES
        building_geometry.cpp
        building_mesh.cpp
        elevator_mesh.cpp
        mesh_builder.cpp
        planar.cpp
        polygon_booleans.cpp
        slab_mesh.cpp
        stair_mesh.cpp
        triangulation.cpp
        wall_footprints.cpp
        wall_solid.cpp
    DEPENDS libfloor::model
    PRIVATE_DEPENDS CGAL::CGAL)

# GCC reports possible null dereferences (and, in CGAL::is_simple_2, an uninitialised variable)
# deep inside CGAL's templates after inlining; they are not ours and would drown our own warnings.
set_source_files_properties(polygon_booleans.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
set_source_files_properties(triangulation.cpp PROPERTIES COMPILE_OPTIONS "-Wno-null-dereference;-Wno-maybe-uninitialized")
