# The editor: the document and command layer with GoogleTest (no widgets), the widgets with
# QTest under QT_QPA_PLATFORM=offscreen.
floor_add_test(test_editor_core
    SOURCES
        test_edit_cases.cpp
        test_commands.cpp
        test_element_properties.cpp
        test_recovery.cpp
        test_build_cancel.cpp
        test_ilc_site_import.cpp
        test_building_import.cpp
        test_import_issues.cpp
    LIBS floor_editor_core)

# Widget tests: QTest, offscreen (no display needed). The 3D view needs OpenGL and is covered
# by scripts/editor-screenshots.sh under xvfb instead.
if(TARGET floor_editor_gui)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
    add_executable(test_editor_widgets test_editor_widgets.cpp)
    set_target_properties(test_editor_widgets PROPERTIES AUTOMOC ON)
    target_link_libraries(test_editor_widgets PRIVATE floor_editor_gui Qt6::Test)
    target_compile_features(test_editor_widgets PRIVATE cxx_std_20)
    target_compile_definitions(test_editor_widgets PRIVATE
        FLOOR_SOURCE_DIR="${FLOOR_SOURCE_DIR}" FLOOR_BINARY_DIR="${PROJECT_BINARY_DIR}")
    add_test(NAME test_editor_widgets COMMAND test_editor_widgets)
    set_tests_properties(test_editor_widgets PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/tests/editor/runtime"
        TIMEOUT 300)  # the real ILC site (when present) is opened and built: ~35 s on 2 busy cores

    # Deployment planning: the expected-accuracy overlay and Build > Plan (about 2 s).
    add_executable(test_editor_plan test_editor_plan.cpp)
    set_target_properties(test_editor_plan PROPERTIES AUTOMOC ON)
    target_include_directories(test_editor_plan PRIVATE ${FLOOR_SOURCE_DIR}/tests/libfloor/plan)
    target_link_libraries(test_editor_plan PRIVATE floor_editor_gui Qt6::Test)
    target_compile_features(test_editor_plan PRIVATE cxx_std_20)
    target_compile_definitions(test_editor_plan PRIVATE
        FLOOR_SOURCE_DIR="${FLOOR_SOURCE_DIR}" FLOOR_BINARY_DIR="${PROJECT_BINARY_DIR}")
    add_test(NAME test_editor_plan COMMAND test_editor_plan)
    set_tests_properties(test_editor_plan PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/tests/editor/runtime")

    # File > Import: every importer on the fixtures, the dialog, the notes in the Issues panel.
    add_executable(test_editor_import test_editor_import.cpp)
    set_target_properties(test_editor_import PROPERTIES AUTOMOC ON)
    target_link_libraries(test_editor_import PRIVATE floor_editor_gui Qt6::Test)
    target_compile_features(test_editor_import PRIVATE cxx_std_20)
    target_compile_definitions(test_editor_import PRIVATE
        FLOOR_SOURCE_DIR="${FLOOR_SOURCE_DIR}" FLOOR_BINARY_DIR="${PROJECT_BINARY_DIR}")
    add_test(NAME test_editor_import COMMAND test_editor_import)
    set_tests_properties(test_editor_import PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/tests/editor/runtime")
endif()

# Crash recovery with the real program: floor-editor killed with SIGKILL mid-edit, started again.
# About 30 s: the edits run at the editor's own pace and the autosave at its real timing.
if(TARGET floor-editor)
    floor_add_test(test_editor_crash_recovery
        SOURCES test_editor_crash_recovery.cpp
        LIBS libfloor::core)
    target_compile_definitions(test_editor_crash_recovery PRIVATE FLOOR_EDITOR="$<TARGET_FILE:floor-editor>")
    add_dependencies(test_editor_crash_recovery floor-editor)
endif()
