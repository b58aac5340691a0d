find_package(CGAL REQUIRED)

floor_add_test(test_geometry
    SOURCES
        overlap_area.cpp
        test_wall_footprints.cpp
        test_wall_mesh.cpp
        test_slab_stair_elevator.cpp
        test_random_layouts.cpp
        test_samples_geometry.cpp
    LIBS libfloor::geometry CGAL::CGAL)
set_source_files_properties(overlap_area.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
if(TARGET libfloor::io)
    target_link_libraries(test_geometry PRIVATE libfloor::io)
    target_compile_definitions(test_geometry PRIVATE FLOOR_HAVE_IO=1)
endif()
