# The browser viewer's WebAssembly runtime: the runtime alone compiled by Emscripten in its own
# build tree (build/<preset>/wasm), configured from this source tree with emcmake, as part of the
# default build when Debian's emscripten is installed (scripts/install-deps.sh). The page itself
# (index.html, viewer.js, replay_worker.js) is static; tests/web serves it with the module.
set(FLOOR_BUILD_WEB "AUTO" CACHE STRING "Build the WebAssembly runtime for web/: ON, OFF or AUTO (when emcmake is found)")
set_property(CACHE FLOOR_BUILD_WEB PROPERTY STRINGS AUTO ON OFF)

set(FLOOR_WASM_DIR ${PROJECT_BINARY_DIR}/wasm/bin PARENT_SCOPE)
if(FLOOR_BUILD_WEB STREQUAL "OFF")
    return()
endif()
find_program(FLOOR_EMCMAKE emcmake)
if(NOT FLOOR_EMCMAKE)
    if(FLOOR_BUILD_WEB STREQUAL "ON")
        message(FATAL_ERROR "FLOOR_BUILD_WEB=ON but emcmake was not found (Debian: emscripten)")
    endif()
    message(STATUS "WebAssembly runtime for web/: not built (no emcmake; scripts/install-deps.sh installs emscripten)")
    return()
endif()

include(ExternalProject)
# Debian's emscripten runs its JavaScript tools with node and Debian's node-acorn, which a
# Node.js from elsewhere (e.g. NodeSource) does not look for: NODE_PATH says where it is.
set(env ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs)
ExternalProject_Add(floor_web_wasm
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${PROJECT_BINARY_DIR}/wasm
    CONFIGURE_COMMAND ${env} ${FLOOR_EMCMAKE} ${CMAKE_COMMAND} -S <SOURCE_DIR> -B <BINARY_DIR> -G Ninja
        -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG"
        -DFLOOR_RUNTIME_ONLY=ON -DFLOOR_BUILD_TESTS=OFF -DFLOOR_BUILD_BENCHMARKS=OFF -DFLOOR_BUILD_PYTHON=OFF
        -DFLOOR_BUILD_EDITOR=OFF -DFLOOR_USE_MOLD=OFF
    BUILD_COMMAND ${env} ${CMAKE_COMMAND} --build <BINARY_DIR> --target floor_web
    INSTALL_COMMAND ""
    # The inner build knows its own dependencies: ask it every time.
    BUILD_ALWAYS ON
    BUILD_BYPRODUCTS ${PROJECT_BINARY_DIR}/wasm/bin/floor_web.js ${PROJECT_BINARY_DIR}/wasm/bin/floor_web.wasm)
message(STATUS "WebAssembly runtime for web/: built with ${FLOOR_EMCMAKE} in ${PROJECT_BINARY_DIR}/wasm")
