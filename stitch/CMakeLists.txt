# The stitch module: the algorithm alone. glm and the standard library, nothing graphical,
# no file formats.
add_library(texstitch_stitch
  src/types.cpp
  src/geometry.cpp
  src/box_projection.cpp
  src/face_selection.cpp
  src/occlusion.cpp
  src/image_state.cpp
  src/face_setup.cpp
  src/pixel_codec.cpp
  src/detail_sampling.cpp
  src/stamp.cpp
  src/seam_padding.cpp
  src/report.cpp
  src/stitch.cpp
  src/live_preview.cpp
  src/tangents.cpp
  src/welded_surface.cpp
  src/exponential_map.cpp
  src/wrap_projection.cpp)
add_library(texstitch::stitch ALIAS texstitch_stitch)
target_include_directories(texstitch_stitch PUBLIC include PRIVATE src)
target_link_libraries(texstitch_stitch PUBLIC glm::glm PRIVATE Threads::Threads texstitch_warnings)

# The module's internal headers (stitch/src), for its own stage tests: link this to include
# "occlusion.h" and the like. Nothing outside tests/stitch links it.
add_library(texstitch_stitch_internal INTERFACE)
target_include_directories(texstitch_stitch_internal INTERFACE src)
target_link_libraries(texstitch_stitch_internal INTERFACE texstitch_stitch)
