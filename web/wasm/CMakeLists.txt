# floor_web: the runtime compiled to WebAssembly with its Embind API (floor_web.cpp), for the
# browser viewer in web/. Configured only in an Emscripten build of the runtime alone
# (web/CMakeLists.txt sets one up from the default build). Output: floor_web.js + floor_web.wasm,
# loaded by web/replay_worker.js.
add_executable(floor_web floor_web.cpp)
floor_target(floor_web)
target_link_libraries(floor_web PRIVATE libfloor::runtime libfloor::runtime_tools)
# MODULARIZE: a factory (createFloorWeb) the worker calls, no global Module. The filter needs more
# than the default 16 MiB for 5000 particles and the bundle: memory grows as needed.
target_link_options(floor_web PRIVATE
    --bind
    -sMODULARIZE=1
    -sEXPORT_NAME=createFloorWeb
    -sENVIRONMENT=web,worker
    -sALLOW_MEMORY_GROWTH=1
    -sINITIAL_MEMORY=33554432
    -sFILESYSTEM=1)
set_target_properties(floor_web PROPERTIES SUFFIX ".js")
