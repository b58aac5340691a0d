find_package(CGAL REQUIRED)

# The walkable surface and the navigation mesh (thesis 3.6); the navigation grid (3.5) is built
# from the same walkable surface. CGAL stays in walkable_surface.cpp, nav_mesh_constraints.cpp and
# nav_mesh_triangulation.cpp.
floor_component(nav
    SOURCES
        nav_mesh_constraints.cpp
        nav_mesh_statistics.cpp
        nav_mesh_svg.cpp
        nav_mesh_triangulation.cpp
        walkable_surface.cpp
        walkable_surface_height.cpp
        walkable_surface_stairs.cpp
        nav_grid.cpp
        nav_grid_doors.cpp
        nav_grid_importance.cpp
        nav_grid_raster.cpp
        nav_grid_sight.cpp
        nav_grid_stats.cpp
        nav_grid_svg.cpp
        nav_svg_legend.cpp
    DEPENDS libfloor::model libfloor::geometry libfloor::runtime
    PRIVATE_DEPENDS libfloor::io CGAL::CGAL)

set_source_files_properties(walkable_surface.cpp nav_mesh_constraints.cpp nav_mesh_triangulation.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
