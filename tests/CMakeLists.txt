include(GoogleTest)

set(TEXSTITCH_ASSETS_DIR "${CMAKE_SOURCE_DIR}/../shared/assets" CACHE PATH "The shared real glTF models")

add_library(texstitch_test_support STATIC support/scenes.cpp)
target_include_directories(texstitch_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texstitch_test_support PUBLIC texstitch::stitch PRIVATE texstitch_warnings)

add_executable(test_stitch stitch/test_projection.cpp stitch/test_stitch.cpp)
target_link_libraries(test_stitch PRIVATE texstitch_test_support texstitch::stitch GTest::gtest_main texstitch_warnings)
gtest_discover_tests(test_stitch PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
