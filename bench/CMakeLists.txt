add_executable(bench_stitch bench_stitch.cpp naive.cpp)
target_link_libraries(bench_stitch PRIVATE texstitch::stitch benchmark::benchmark texstitch_warnings)

# The wrap projection's geometry: stitch/src internals through a private include dir.
add_executable(bench_expmap bench_expmap.cpp)
target_include_directories(bench_expmap PRIVATE ${CMAKE_SOURCE_DIR}/stitch/src)
target_link_libraries(bench_expmap PRIVATE texstitch::stitch benchmark::benchmark texstitch_warnings)

add_executable(bench_peak_memory peak_memory.cpp)
target_link_libraries(bench_peak_memory PRIVATE texstitch::stitch texstitch_warnings)

# The editor's frame time and change-to-preview latency, drawn by OSMesa.
if(TARGET texstitch_offscreen)
  add_executable(bench_editor bench_editor.cpp)
  target_compile_definitions(bench_editor PRIVATE TEXSTITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TEXSTITCH_ASSETS_DIR="${TEXSTITCH_ASSETS_DIR}")
  target_include_directories(bench_editor PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(bench_editor PRIVATE texstitch_offscreen texstitch_editor_ui texstitch_warnings)
endif()
