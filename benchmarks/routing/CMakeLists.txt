floor_add_benchmark(bench_routing
    SOURCES bench_routing.cpp
    LIBS libfloor::bundle libfloor::nav libfloor::generate libfloor::io libfloor::runtime)

# Side by side with Recast/Detour (zlib; Debian librecast-dev): a benchmark-only dependency,
# linked into this program and never into the runtime. Without it the program is not built.
find_path(FLOOR_RECAST_INCLUDE_DIR Recast.h PATH_SUFFIXES recastnavigation)
find_library(FLOOR_RECAST_LIBRARY Recast)
find_library(FLOOR_DETOUR_LIBRARY Detour)
if(FLOOR_RECAST_INCLUDE_DIR AND FLOOR_RECAST_LIBRARY AND FLOOR_DETOUR_LIBRARY)
    floor_add_benchmark(bench_routing_vs_detour
        SOURCES bench_routing_vs_detour.cpp detour_reference.cpp
        LIBS libfloor::bundle libfloor::nav libfloor::generate libfloor::geometry libfloor::runtime
             ${FLOOR_RECAST_LIBRARY} ${FLOOR_DETOUR_LIBRARY})
    target_include_directories(bench_routing_vs_detour SYSTEM PRIVATE ${FLOOR_RECAST_INCLUDE_DIR})
else()
    message(STATUS "Recast/Detour not found (Debian: librecast-dev): bench_routing_vs_detour is not built")
endif()
