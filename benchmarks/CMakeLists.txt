# Benchmarks print figures (time, memory, sizes); they are programs, not tests, so timing never
# makes CI flaky. Run them from the build tree: build/default/bin/bench_<name>.
find_package(benchmark QUIET)

# floor_add_benchmark(NAME SOURCES... LIBS targets...)
function(floor_add_benchmark name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS})
    target_compile_features(${name} PRIVATE cxx_std_20)
    target_compile_definitions(${name} PRIVATE FLOOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
endfunction()

add_subdirectory(wifi)
add_subdirectory(nav)
add_subdirectory(routing)
add_subdirectory(bundle)
add_subdirectory(localizer)
add_subdirectory(simulation)
if(TARGET floor_editor_gui)
    add_subdirectory(editor)
endif()
