find_package(CGAL REQUIRED)

floor_add_test(test_geometry
    SOURCES
        overlap_area.cpp
        test_building_geometry.cpp
        test_wall_footprints.cpp
        test_wall_mesh.cpp
        test_slab_stair_elevator.cpp
        test_random_layouts.cpp
        test_join_regressions.cpp
        test_samples_geometry.cpp
        coplanar_faces.cpp
        test_coplanar_faces.cpp
    LIBS libfloor::geometry libfloor::io libfloor::generate CGAL::CGAL)
set_source_files_properties(overlap_area.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
