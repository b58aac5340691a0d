# The Python module's pytest suite (Debian's python3-pytest under FLOOR_PYTHON), on a bundle and a
# walk the session compiles and simulates with this build's mapcompiler and floor-localize.
add_test(NAME python.pytest
    COMMAND ${FLOOR_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
        --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest)
set_tests_properties(python.pytest PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FLOOR_SOURCE_DIR=${FLOOR_SOURCE_DIR};FLOOR_MAPCOMPILER=$<TARGET_FILE:mapcompiler>;FLOOR_LOCALIZE=$<TARGET_FILE:floor_localize>")
