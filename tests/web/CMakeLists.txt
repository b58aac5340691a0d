# web.viewer_replay: tests/web/check_web_viewer.py serves web/ with the WebAssembly runtime
# (web/CMakeLists.txt), the office sample's bundle and its simulated walk, replays the walk in
# headless Chromium and natively, compares, and saves out/web_viewer.png.
find_program(FLOOR_CHROMIUM NAMES chromium chromium-browser)
add_test(NAME web.viewer_replay
    COMMAND ${FLOOR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_web_viewer.py
        --source-dir ${FLOOR_SOURCE_DIR}
        --wasm-dir ${FLOOR_WASM_DIR}
        --mapcompiler $<TARGET_FILE:mapcompiler>
        --floor-localize $<TARGET_FILE:floor_localize>
        --chromium ${FLOOR_CHROMIUM}
        --out-dir ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(web.viewer_replay PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 400)
