# Warnings for our own targets only (never for third-party headers, which come in as SYSTEM).
function(floor_set_warnings target)
    if(MSVC)
        target_compile_options(${target} PRIVATE /W4)
        if(FLOOR_WARNINGS_AS_ERRORS)
            target_compile_options(${target} PRIVATE /WX)
        endif()
    else()
        target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
            -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
            -Wconversion -Wno-sign-conversion -Wnull-dereference -Wdouble-promotion -Wformat=2)
        if(FLOOR_WARNINGS_AS_ERRORS)
            target_compile_options(${target} PRIVATE -Werror)
        endif()
    endif()
endfunction()

# Common settings for a library or program of this project.
function(floor_target target)
    target_compile_features(${target} PUBLIC cxx_std_20)
    set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
    floor_set_warnings(${target})
endfunction()
