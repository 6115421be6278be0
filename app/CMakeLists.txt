# The bake pipeline shared by the command line and the editor's Export.
add_library(texstitch_bake src/bake.cpp src/cli.cpp src/cli_args.cpp src/cli_batch.cpp src/cli_print.cpp
            src/layers.cpp src/shared_inputs.cpp)
target_include_directories(texstitch_bake PUBLIC src)
target_link_libraries(texstitch_bake PUBLIC texstitch::io texstitch::stitch PRIVATE nlohmann_json::nlohmann_json texstitch_warnings)

# The editor's GL-free logic: the document with its undo history and live preview, picking,
# placing the cube, the gizmo's geometry and drags.
add_library(texstitch_editor_core src/editor/placement.cpp src/editor/gizmo.cpp src/editor/document.cpp)
target_include_directories(texstitch_editor_core PUBLIC src)
target_link_libraries(texstitch_editor_core PUBLIC texstitch_bake texstitch::stitch texstitch::engine PRIVATE texstitch_warnings)

# The editor's window contents (Dear ImGui + the engine): the Editor, which composes the panels
# (one file each in src/editor/panels/) and draws the viewport. No GL provider: the executable
# links GLVND, the offscreen tests OSMesa.
add_library(texstitch_editor_ui
  src/editor/editor.cpp
  src/editor/file_browser.cpp
  src/editor/input_queue.cpp
  src/editor/panels/common.cpp
  src/editor/panels/layout.cpp
  src/editor/panels/menu_bar.cpp
  src/editor/panels/layers_panel.cpp
  src/editor/panels/stitch_panel.cpp
  src/editor/panels/texture_panel.cpp
  src/editor/panels/warnings_panel.cpp
  src/editor/panels/log_panel.cpp
  src/editor/panels/status_bar.cpp
  src/editor/panels/viewport_window.cpp
  src/editor/panels/modals.cpp)
target_link_libraries(texstitch_editor_ui PUBLIC texstitch_editor_core texstitch_imgui_opengl3 PRIVATE texstitch_warnings)

add_executable(texstitch src/main.cpp src/host_glfw.cpp src/host_offscreen.cpp)
target_link_libraries(texstitch PRIVATE texstitch_bake texstitch_editor_ui texstitch_imgui_glfw glfw OpenGL::OpenGL OpenGL::EGL texstitch_warnings)
