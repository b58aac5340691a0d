floor_add_test(test_walkable_surface
    SOURCES test_walkable_surface.cpp
    LIBS libfloor::nav libfloor::io)
floor_add_test(test_nav_grid SOURCES test_nav_grid.cpp test_nav_grid_office.cpp LIBS libfloor::nav libfloor::bundle libfloor::io)
floor_add_test(test_nav_mesh
    SOURCES test_nav_mesh.cpp test_nav_mesh_locate.cpp
    LIBS libfloor::nav libfloor::io libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_nav_samples SOURCES test_nav_samples.cpp LIBS libfloor::nav libfloor::bundle libfloor::io libfloor::generate libfloor::runtime libfloor::runtime_tools)
floor_add_test(test_nav_mesh_regressions
    SOURCES test_nav_mesh_regressions.cpp
    LIBS libfloor::nav libfloor::io libfloor::validate)
