include(GoogleTest)

set(TEXSTITCH_ASSETS_DIR "${CMAKE_SOURCE_DIR}/../shared/assets" CACHE PATH "The shared real glTF models")

add_library(texstitch_test_support STATIC support/scenes.cpp)
target_include_directories(texstitch_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texstitch_test_support PUBLIC texstitch::stitch PRIVATE texstitch_warnings)

# One file per stage of stitch/src, and test_stitch.cpp for the whole pipeline. Links the stitch
# layer alone (its internal headers included through texstitch_stitch_internal).
add_executable(test_stitch
  stitch/test_parallel.cpp
  stitch/test_box_projection.cpp
  stitch/test_face_selection.cpp
  stitch/test_occlusion.cpp
  stitch/test_uv_raster.cpp
  stitch/test_detail_sampling.cpp
  stitch/test_compositing.cpp
  stitch/test_stamp.cpp
  stitch/test_seam_padding.cpp
  stitch/test_report.cpp
  stitch/test_normals.cpp
  stitch/test_live_preview.cpp
  stitch/test_wrap_projection.cpp
  stitch/test_stitch.cpp)
target_link_libraries(test_stitch PRIVATE texstitch_test_support texstitch_stitch_internal GTest::gtest_main texstitch_warnings)
gtest_discover_tests(test_stitch PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

# The wrap projection's geometry (stitch/src internals, through texstitch_stitch_internal).
add_executable(test_exponential_map stitch/test_exponential_map.cpp)
target_link_libraries(test_exponential_map PRIVATE texstitch_stitch_internal GTest::gtest_main texstitch_warnings)
gtest_discover_tests(test_exponential_map PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_library(texstitch_cpu_render STATIC support/cpu_render.cpp)
target_include_directories(texstitch_cpu_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texstitch_cpu_render PUBLIC texstitch::stitch PRIVATE texstitch_warnings)

add_executable(render_view tools/render_view.cpp)
target_link_libraries(render_view PRIVATE texstitch_cpu_render texstitch::io texstitch_warnings)

add_executable(test_io io/test_files.cpp io/test_text.cpp io/test_image_io.cpp io/test_model.cpp
                       io/test_gltf_loader.cpp io/test_obj_loader.cpp io/test_project.cpp
                       io/test_gltf_writer.cpp io/test_assimp_loader.cpp io/test_udim.cpp)
target_compile_definitions(test_io PRIVATE TEXSTITCH_ASSETS_DIR="${TEXSTITCH_ASSETS_DIR}"
                                           TEXSTITCH_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
target_link_libraries(test_io PRIVATE texstitch_test_support texstitch::io nlohmann_json::nlohmann_json GTest::gtest_main texstitch_warnings)
gtest_discover_tests(test_io PROPERTIES LABELS "io" DISCOVERY_TIMEOUT 60)

add_executable(test_e2e e2e/test_bake.cpp e2e/test_material_bake.cpp e2e/test_round_trip.cpp
                        e2e/test_formats_bake.cpp e2e/test_udim_bake.cpp)
target_compile_definitions(test_e2e PRIVATE TEXSTITCH_ASSETS_DIR="${TEXSTITCH_ASSETS_DIR}" TEXSTITCH_EXE="$<TARGET_FILE:texstitch>"
                                            TEXSTITCH_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
target_link_libraries(test_e2e PRIVATE texstitch_bake texstitch_cpu_render texstitch_test_support nlohmann_json::nlohmann_json GTest::gtest_main texstitch_warnings)
add_dependencies(test_e2e texstitch)
gtest_discover_tests(test_e2e PROPERTIES LABELS "e2e" DISCOVERY_TIMEOUT 60)

add_executable(test_cli e2e/test_cli.cpp e2e/test_cli_args.cpp e2e/test_cli_batch.cpp e2e/test_cli_formats.cpp)
target_compile_definitions(test_cli PRIVATE TEXSTITCH_ASSETS_DIR="${TEXSTITCH_ASSETS_DIR}" TEXSTITCH_EXE="$<TARGET_FILE:texstitch>"
                                            TEXSTITCH_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
target_include_directories(test_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_cli PRIVATE texstitch_bake texstitch_test_support nlohmann_json::nlohmann_json GTest::gtest_main texstitch_warnings)
add_dependencies(test_cli texstitch)
gtest_discover_tests(test_cli PROPERTIES LABELS "cli" DISCOVERY_TIMEOUT 60)

# The editor rendered offscreen by the executable itself (EGL + the GL driver): label gl, since
# the driver is not built with the sanitizers.
add_executable(test_screenshot e2e/test_screenshot.cpp)
target_compile_definitions(test_screenshot PRIVATE TEXSTITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TEXSTITCH_ASSETS_DIR="${TEXSTITCH_ASSETS_DIR}" TEXSTITCH_EXE="$<TARGET_FILE:texstitch>")
target_include_directories(test_screenshot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_screenshot PRIVATE texstitch::io GTest::gtest_main texstitch_warnings)
add_dependencies(test_screenshot texstitch)
gtest_discover_tests(test_screenshot PROPERTIES LABELS "gl" DISCOVERY_TIMEOUT 60
                     ENVIRONMENT "XDG_STATE_HOME=${CMAKE_CURRENT_BINARY_DIR}/state")

# The editor in a real window under Xvfb with 400 ms frames, driven by xdotool: key taps shorter
# than a frame all arrive (the host's input queue). Skipped without Xvfb or xdotool.
add_test(NAME window.key_taps_shorter_than_a_frame_all_arrive
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/test_window_input.sh $<TARGET_FILE:texstitch>
                 ${CMAKE_SOURCE_DIR}/resources/samples/cesium-man)
set_tests_properties(window.key_taps_shorter_than_a_frame_all_arrive PROPERTIES
                     LABELS "gl" SKIP_RETURN_CODE 77 TIMEOUT 120)

# Engine tests draw into an OSMesa context; they link Mesa's libOSMesa as their GL provider.
find_library(OSMESA_LIBRARY OSMesa)
if(TEXSTITCH_GL_TESTS AND NOT OSMESA_LIBRARY)
  message(FATAL_ERROR "libOSMesa not found, so the GL tests (label gl) cannot be built: install "
                      "libosmesa6-dev (scripts/deps.sh does), or configure with "
                      "-DTEXSTITCH_GL_TESTS=OFF to build without them")
endif()
if(TEXSTITCH_GL_TESTS)
  add_library(texstitch_offscreen STATIC support/osmesa_context.cpp support/image_compare.cpp
                                         support/scaled_sample.cpp)
  target_compile_definitions(texstitch_offscreen PRIVATE TEXSTITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_include_directories(texstitch_offscreen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(texstitch_offscreen PUBLIC ${OSMESA_LIBRARY} texstitch::io texstitch::stitch PRIVATE texstitch_warnings)

  add_executable(test_engine engine/test_viewport.cpp)
  target_compile_definitions(test_engine PRIVATE TEXSTITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TEXSTITCH_ASSETS_DIR="${TEXSTITCH_ASSETS_DIR}"
                                                 TEXSTITCH_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  # The engine's layer and below only (engine, io, stitch): no app code.
  target_link_libraries(test_engine PRIVATE texstitch_offscreen texstitch_test_support texstitch::engine texstitch::io texstitch::stitch GTest::gtest_main texstitch_warnings)
  gtest_discover_tests(test_engine PROPERTIES LABELS "gl" DISCOVERY_TIMEOUT 60)

  # The whole editor window (ImGui included) with synthesized input, drawn by OSMesa.
  add_executable(test_editor_window editor/test_editor_window.cpp)
  target_compile_definitions(test_editor_window PRIVATE TEXSTITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TEXSTITCH_ASSETS_DIR="${TEXSTITCH_ASSETS_DIR}")
  target_link_libraries(test_editor_window PRIVATE texstitch_offscreen texstitch_editor_ui GTest::gtest_main texstitch_warnings)
  gtest_discover_tests(test_editor_window PROPERTIES LABELS "gl" DISCOVERY_TIMEOUT 60
                       ENVIRONMENT "XDG_STATE_HOME=${CMAKE_CURRENT_BINARY_DIR}/state")
endif()

add_executable(test_editor editor/test_placement.cpp editor/test_document.cpp)
target_compile_definitions(test_editor PRIVATE TEXSTITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TEXSTITCH_ASSETS_DIR="${TEXSTITCH_ASSETS_DIR}")
target_link_libraries(test_editor PRIVATE texstitch_editor_core texstitch_test_support nlohmann_json::nlohmann_json GTest::gtest_main texstitch_warnings)
gtest_discover_tests(test_editor PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60
                     ENVIRONMENT "XDG_STATE_HOME=${CMAKE_CURRENT_BINARY_DIR}/state")

# The render-back judge of issue 11 (support/render_judge.*, docs/quality.md): plain CPU code, no
# GL, none of the stitch module's internals. Its self-tests are quick (label unit, so they also
# run under the sanitizers); the sweep over every shared model is label quality.
add_library(texstitch_render_judge STATIC support/render_judge.cpp)
target_include_directories(texstitch_render_judge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texstitch_render_judge PUBLIC texstitch::stitch PRIVATE texstitch_warnings)

add_executable(test_render_judge support/test_render_judge.cpp)
target_link_libraries(test_render_judge PRIVATE texstitch_render_judge texstitch_test_support GTest::gtest_main texstitch_warnings)
gtest_discover_tests(test_render_judge PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_executable(test_quality e2e/test_quality.cpp)
target_compile_definitions(test_quality PRIVATE TEXSTITCH_ASSETS_DIR="${TEXSTITCH_ASSETS_DIR}")
target_link_libraries(test_quality PRIVATE texstitch_render_judge texstitch::io GTest::gtest_main texstitch_warnings)
gtest_discover_tests(test_quality PROPERTIES LABELS "quality" DISCOVERY_TIMEOUT 60)
