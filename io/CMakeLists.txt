# The io layer: files in and out. Models through tinygltf, tinyobjloader and Assimp (FBX, Collada,
# 3DS, ...), images through
# OpenImageIO, projects through nlohmann-json. Depends on the stitch module's plain types only.
add_library(texstitch_io
  src/files.cpp
  src/text.cpp
  src/image_io.cpp
  src/model.cpp
  src/gltf_loader.cpp
  src/obj_loader.cpp
  src/assimp_loader.cpp
  src/udim.cpp
  src/project.cpp
  src/gltf_writer.cpp)
add_library(texstitch::io ALIAS texstitch_io)
target_include_directories(texstitch_io PUBLIC include PRIVATE src)
target_link_libraries(texstitch_io
  PUBLIC texstitch::stitch
  PRIVATE TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader PkgConfig::ASSIMP OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
          texstitch_warnings)
