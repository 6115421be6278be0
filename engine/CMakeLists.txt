# The engine: renders a Scene into whatever GL context is current. It calls GL entry points
# directly; each executable links its GL provider (the editor GLVND's libOpenGL, the offscreen
# tests libOSMesa), so one code path serves both.
set(TEXSTITCH_SHADERS ${CMAKE_SOURCE_DIR}/shaders/mesh.vert ${CMAKE_SOURCE_DIR}/shaders/mesh.frag
                      ${CMAKE_SOURCE_DIR}/shaders/overlay.vert ${CMAKE_SOURCE_DIR}/shaders/overlay.frag)
set(TEXSTITCH_SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/shaders.h)
add_custom_command(
  OUTPUT ${TEXSTITCH_SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUT=${TEXSTITCH_SHADER_HEADER} "-DSHADERS=${TEXSTITCH_SHADERS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${TEXSTITCH_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

add_library(texstitch_engine src/camera.cpp src/renderer.cpp ${TEXSTITCH_SHADER_HEADER})
add_library(texstitch::engine ALIAS texstitch_engine)
target_include_directories(texstitch_engine PUBLIC include PRIVATE src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(texstitch_engine PUBLIC texstitch::stitch glm::glm PRIVATE texstitch_warnings)
