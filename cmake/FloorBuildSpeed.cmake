# Quicker builds where the tools are installed (scripts/install-deps.sh installs both): ccache in
# front of the compiler and mold as the linker. A rebuild after touching one file of libfloor
# relinks dozens of programs (mapcompiler alone is 260 MB with its debug info), which the default
# linker takes about three times as long for.
option(FLOOR_USE_CCACHE "Compile through ccache when it is installed and no launcher is set" ON)
option(FLOOR_USE_MOLD "Link with mold when the compiler can use it" ON)

if(FLOOR_USE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    find_program(FLOOR_CCACHE_PROGRAM ccache)
    if(FLOOR_CCACHE_PROGRAM)
        # Paths relative to the source tree and no working directory in the hash: clones and
        # worktrees of the project share their compiled objects.
        set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
                                        ${FLOOR_CCACHE_PROGRAM})
        message(STATUS "Compiling through ccache: ${FLOOR_CCACHE_PROGRAM}")
    endif()
endif()

if(FLOOR_USE_MOLD AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    include(CheckLinkerFlag)
    check_linker_flag(CXX "-fuse-ld=mold" FLOOR_LINKER_MOLD)
    if(FLOOR_LINKER_MOLD)
        add_link_options(-fuse-ld=mold)
    endif()
endif()

# Debug info without GCC's variable-tracking assignments, which cost a sixth of the compile of the
# CGAL units (libfloor/src/nav/walkable_surface.cpp: 52.7 s of CPU with, 43.5 s without;
# benchmarks/build_time/compile-units.sh). The code is the same, and the debug info keeps every type,
# function and line; only where an optimized-out variable lives is known less often.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options($<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CONFIG:RelWithDebInfo>>:-fno-var-tracking-assignments>)
endif()
