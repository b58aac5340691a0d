# Every libfloor component includes the public headers of itself and of the components it links
# (directly or through them) only. All components share libfloor/include, so the compiler would
# let any header through: a component including one of a component that links it (nav including
# a bundle header while bundle links nav) makes a cycle the libraries do not show.
#
# cmake -DLINKS=<build>/libfloor_component_links.cmake -DSOURCE_DIR=<source> -P component_includes.cmake

cmake_minimum_required(VERSION 3.25)

include(${LINKS})  # FLOOR_COMPONENT_NAMES, and FLOOR_LINKS_<name> per component

set(problems "")
set(checked 0)
foreach(component ${FLOOR_COMPONENT_NAMES})
    set(allowed ${component})
    set(queue ${FLOOR_LINKS_${component}})
    while(queue)
        list(POP_FRONT queue linked)
        if(NOT linked IN_LIST allowed)
            list(APPEND allowed ${linked})
            list(APPEND queue ${FLOOR_LINKS_${linked}})
        endif()
    endwhile()
    file(GLOB files ${SOURCE_DIR}/libfloor/src/${component}/*.cpp ${SOURCE_DIR}/libfloor/src/${component}/*.hpp
         ${SOURCE_DIR}/libfloor/include/libfloor/${component}/*.hpp)
    foreach(file ${files})
        math(EXPR checked "${checked} + 1")
        file(STRINGS ${file} includes REGEX "^#include [<\"]libfloor/[a-z_0-9]+/")
        foreach(line ${includes})
            string(REGEX REPLACE "^#include [<\"]libfloor/([a-z_0-9]+)/.*$" "\\1" used "${line}")
            if(NOT used IN_LIST allowed)
                file(RELATIVE_PATH relative ${SOURCE_DIR} ${file})
                string(APPEND problems "\n  ${relative}: ${line}: libfloor::${component} does not link libfloor::${used}")
            endif()
        endforeach()
    endforeach()
endforeach()

if(checked EQUAL 0)
    message(FATAL_ERROR "no libfloor sources found under ${SOURCE_DIR}/libfloor")
endif()
if(problems)
    message(FATAL_ERROR "headers of components not linked:${problems}\n"
                        "Link the component in its floor_component(... DEPENDS/PRIVATE_DEPENDS), or move the code to the component that may include it.")
endif()
message(STATUS "${checked} libfloor files include only headers of the components they link")
