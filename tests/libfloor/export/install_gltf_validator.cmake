# Installs the Khronos glTF validator beside tests/tools/validate-gltf.js (npm ci, pinned by
# package-lock.json). Run as: cmake -DNODE=... -DNPM=... -DTOOLS_DIR=... -P install_gltf_validator.cmake
if(NOT NODE OR NOT EXISTS "${NODE}")
    message(FATAL_ERROR "Node.js is not installed (looked for 'node' on the PATH): the glTF validation "
                        "tests need Node.js 18 or newer and npm (Debian: apt-get install nodejs npm).")
endif()
if(NOT NPM OR NOT EXISTS "${NPM}")
    message(FATAL_ERROR "npm is not installed: the glTF validation tests install the Khronos validator "
                        "with 'npm ci' (Debian: apt-get install npm).")
endif()
if(EXISTS "${TOOLS_DIR}/node_modules/gltf-validator/package.json")
    message(STATUS "gltf-validator is already installed in ${TOOLS_DIR}/node_modules")
    return()
endif()
execute_process(COMMAND "${NPM}" ci --prefix "${TOOLS_DIR}" --no-audit --no-fund
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
    message(FATAL_ERROR "'npm ci --prefix ${TOOLS_DIR}' failed (${result}): is the npm registry reachable?")
endif()
