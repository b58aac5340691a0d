# libfloor's libFuzzer targets, built by clang with AddressSanitizer and UBSan:
#   fuzz_floorplan     parseFloorplan, validateBuilding on what it read, and on small buildings
#                      that validate cleanly computeWalkableSurface (the build up to the surface)
#   fuzz_geojson       importGeoJson on one GeoJSON file (generic, or IMDF features in one file)
#   fuzz_ilc_layout    importIlcLayout on one or two floor folders written from the input
# Seeds: docs/fuzzing.md.
#
# Two ways in:
# - standalone (what the CTests libfloor.fuzz_* do): only the libraries the targets link are
#   compiled (of the importers only GeoJSON, IMDF and ILC), all of them instrumented:
#     cmake -S libfloor/fuzz -B build/default/fuzz-libfloor -G Ninja -DCMAKE_CXX_COMPILER=clang++
# - as part of the whole tree with the "fuzz" preset (FLOOR_BUILD_FUZZERS=ON), which instruments
#   every target by its CMAKE_CXX_FLAGS.
cmake_minimum_required(VERSION 3.25)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
    project(floor_libfloor_fuzz LANGUAGES CXX)
    if(NOT CMAKE_BUILD_TYPE)
        set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
    endif()
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "the fuzz targets need clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
    endif()
    set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
    list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/../../cmake)
    include(FloorWarnings)
    # Every library below is instrumented; the targets add libFuzzer's main at link time. Line
    # tables only and -O1: CGAL's templates with full debug info at -O2 cost minutes more to
    # compile, and a sanitizer report needs no more than file and line. UBSan's vptr check is
    # off: CGAL's arrangement iterators (CGAL/Arrangement_2/Arrangement_2_iterators.h, behind
    # every polygon Boolean) downcast a DCEL face to the arrangement's derived Face type, which
    # the check reports on the first Boolean; suppressed at run time instead (UBSAN_OPTIONS
    # suppressions, vptr_check) it made the walkable surface of the nav-mesh-star-hole
    # regression take 22.8 s (0.56 s without the check).
    string(APPEND CMAKE_CXX_FLAGS " -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
    set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -gline-tables-only -DNDEBUG")
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../runtime runtime EXCLUDE_FROM_ALL)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. libfloor EXCLUDE_FROM_ALL)

    # The importers the targets reach (GeoJSON, IMDF, ILC layout) without the OSM, DXF and
    # IndoorGML readers, whose libraries (libosmium, dxflib, pugixml) would double the build's time.
    get_target_property(import_sources floor_import SOURCES)
    get_target_property(import_dir floor_import SOURCE_DIR)
    list(FILTER import_sources EXCLUDE REGEX "^(osm|dxf|indoorgml)_")
    list(TRANSFORM import_sources PREPEND ${import_dir}/)
    # Imported targets are seen only where they were found: again here.
    find_package(nlohmann_json 3.10 REQUIRED)
    find_package(CGAL REQUIRED)
    find_package(PROJ 9 CONFIG REQUIRED)
    add_library(floor_import_fuzzing STATIC ${import_sources})
    target_include_directories(floor_import_fuzzing PRIVATE ${import_dir})
    target_link_libraries(floor_import_fuzzing PUBLIC libfloor::model
        PRIVATE nlohmann_json::nlohmann_json libfloor::runtime_tools libfloor::io libfloor::validate CGAL::CGAL PROJ::proj)
    floor_target(floor_import_fuzzing)
    set(import_library floor_import_fuzzing)
else()
    set(import_library libfloor::import)
endif()

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "the fuzz targets need clang (libFuzzer); use the fuzz preset")
endif()

add_executable(fuzz_floorplan fuzz_floorplan.cpp)
target_link_libraries(fuzz_floorplan PRIVATE libfloor::io libfloor::validate libfloor::nav)
add_executable(fuzz_geojson fuzz_geojson.cpp)
target_link_libraries(fuzz_geojson PRIVATE ${import_library} libfloor::io)
add_executable(fuzz_ilc_layout fuzz_ilc_layout.cpp)
target_link_libraries(fuzz_ilc_layout PRIVATE ${import_library} libfloor::io)

foreach(fuzzer fuzz_floorplan fuzz_geojson fuzz_ilc_layout)
    target_compile_features(${fuzzer} PRIVATE cxx_std_20)
    target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined)
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
