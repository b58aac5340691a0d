# libfloor_rt for Python: the runtime (Apache-2.0, no libfloor) bound with pybind11 as a module
# importable from ${PROJECT_BINARY_DIR}/python (PYTHONPATH). Configured by the top level when
# FLOOR_PYTHON has pybind11 and NumPy.

pybind11_add_module(floor_python MODULE
    src/bundle_bindings.cpp
    src/event_bindings.cpp
    src/localizer_bindings.cpp
    src/module.cpp
    src/routing_bindings.cpp)
set_target_properties(floor_python PROPERTIES
    OUTPUT_NAME libfloor_rt
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_compile_features(floor_python PRIVATE cxx_std_20)
target_link_libraries(floor_python PRIVATE libfloor::runtime libfloor::runtime_tools)
