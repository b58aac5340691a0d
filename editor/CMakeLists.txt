# The Qt 6 floorplan editor (GPL-3.0-or-later, links libfloor):
#   floor_editor_core  document, undo commands, clipboard, recovery, edit scripts: Qt Core/Gui only
#   floor_editor_gui   main window, floor views, tools, panels, 3D view: Qt Widgets
#   floor-editor       the program (app/main.cpp)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent OpenGL OpenGLWidgets)
find_package(Qt6 6.4 QUIET COMPONENTS Pdf)

set(CMAKE_AUTOMOC ON)

add_library(floor_editor_core STATIC
    core/add_elements_command.cpp
    core/autosaver.cpp
    core/background_calibration.cpp
    core/change_elements_command.cpp
    core/building_import.cpp
    core/building_properties.cpp
    core/change_building_command.cpp
    core/change_floor_command.cpp
    core/clipboard_json.cpp
    core/document.cpp
    core/document_edits.cpp
    core/edit_script.cpp
    core/element_kind.cpp
    core/element_properties.cpp
    core/element_store.cpp
    core/element_transform.cpp
    core/floor_commands.cpp
    core/floor_properties.cpp
    core/floor_references.cpp
    core/id_allocator.cpp
    core/ilc_site_import.cpp
    core/import_issues.cpp
    core/proposed_devices.cpp
    core/recovery_store.cpp
    core/remove_elements_command.cpp
    core/set_proposal_state_command.cpp
    core/wifi_model_text.cpp)
target_include_directories(floor_editor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(floor_editor_core PUBLIC libfloor::core Qt6::Core Qt6::Gui)
floor_target(floor_editor_core)

add_library(floor_editor_gui STATIC
    gui/background_image.cpp
    gui/build_controller.cpp
    gui/building_view_3d.cpp
    gui/built_map.cpp
    gui/background_tool.cpp
    gui/calibrate_tool.cpp
    gui/camera_framing.cpp
    gui/element_style.cpp
    gui/floor_scene.cpp
    gui/floor_view.cpp
    gui/floors_panel.cpp
    gui/georeference_background_dialog.cpp
    gui/import_dialog.cpp
    gui/issues_panel.cpp
    gui/label_placement.cpp
    gui/main_window.cpp
    gui/main_window_files.cpp
    gui/main_window_import.cpp
    gui/opening_tool.cpp
    gui/plan_controller.cpp
    gui/plan_dialog.cpp
    gui/plan_panel.cpp
    gui/plan_label.cpp
    gui/point_tool.cpp
    gui/point_chain_tool.cpp
    gui/polygon_tool.cpp
    gui/property_panel.cpp
    gui/property_table.cpp
    gui/route_tool.cpp
    gui/script_runner.cpp
    gui/select_tool.cpp
    gui/snapping.cpp
    gui/stair_tool.cpp
    gui/tool.hpp
    gui/walk_drawing.cpp
    gui/walk_tool.cpp
    gui/wall_tool.cpp)
target_link_libraries(floor_editor_gui
    PUBLIC floor_editor_core libfloor::runtime Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
    PRIVATE Qt6::Concurrent)
if(TARGET Qt6::Pdf)
    target_link_libraries(floor_editor_gui PRIVATE Qt6::Pdf)
    target_compile_definitions(floor_editor_gui PRIVATE FLOOR_EDITOR_HAVE_PDF)
endif()
floor_target(floor_editor_gui)

add_executable(floor-editor app/main.cpp)
target_link_libraries(floor-editor PRIVATE floor_editor_gui)
floor_target(floor-editor)
