# The bake pipeline shared by the command line and (later) the editor.
add_library(texstitch_bake src/bake.cpp src/cli.cpp)
target_include_directories(texstitch_bake PUBLIC src)
target_link_libraries(texstitch_bake PUBLIC texstitch::io texstitch::stitch PRIVATE nlohmann_json::nlohmann_json texstitch_warnings)

# The editor's GL-free logic: picking, placing the cube, undo.
add_library(texstitch_editor_core src/editor/placement.cpp)
target_include_directories(texstitch_editor_core PUBLIC src)
target_link_libraries(texstitch_editor_core PUBLIC texstitch::stitch texstitch::engine PRIVATE texstitch_warnings)

add_executable(texstitch src/main.cpp)
target_link_libraries(texstitch PRIVATE texstitch_bake texstitch_warnings)
