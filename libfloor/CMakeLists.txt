# libfloor: the building model and everything derived from it. GPL-3.0-or-later (links CGAL).
# One static library per component, so that each stage links only what it needs;
# libfloor::core gathers them for the command line and the editor.

find_package(nlohmann_json 3.10 REQUIRED)

# floor_component(NAME SOURCES... [DEPENDS targets...] [PRIVATE_DEPENDS targets...])
function(floor_component name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
    add_library(floor_${name} STATIC ${ARG_SOURCES})
    add_library(libfloor::${name} ALIAS floor_${name})
    target_include_directories(floor_${name} PUBLIC
        $<BUILD_INTERFACE:${CMAKE_CURRENT_FUNCTION_LIST_DIR}/include>
        $<INSTALL_INTERFACE:include>)
    target_include_directories(floor_${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/src)
    target_link_libraries(floor_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
    floor_target(floor_${name})
    set_property(GLOBAL APPEND PROPERTY FLOOR_COMPONENTS floor_${name})
    # The components it links, for the include check (tests/libfloor/component_includes.cmake).
    set(links "")
    foreach(dependency ${ARG_DEPENDS} ${ARG_PRIVATE_DEPENDS})
        if(dependency MATCHES "^libfloor::(.+)$")
            list(APPEND links ${CMAKE_MATCH_1})
        endif()
    endforeach()
    set_property(GLOBAL APPEND_STRING PROPERTY FLOOR_COMPONENT_LINKS "set(FLOOR_LINKS_${name} \"${links}\")\n")
endfunction()

set(FLOOR_COMPONENT_DIRS model io validate import generate geometry wifi export bundle nav plan)
foreach(component ${FLOOR_COMPONENT_DIRS})
    add_subdirectory(src/${component})
endforeach()

get_property(links GLOBAL PROPERTY FLOOR_COMPONENT_LINKS)
file(WRITE ${PROJECT_BINARY_DIR}/libfloor_component_links.cmake
     "set(FLOOR_COMPONENT_NAMES \"${FLOOR_COMPONENT_DIRS}\")\n${links}")

get_property(components GLOBAL PROPERTY FLOOR_COMPONENTS)
add_library(floor_core INTERFACE)
add_library(libfloor::core ALIAS floor_core)
target_link_libraries(floor_core INTERFACE ${components})

if(FLOOR_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()
