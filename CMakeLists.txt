cmake_minimum_required(VERSION 3.22)
project(texstitch VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TEXSTITCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TEXSTITCH_BUILD_BENCH "Build the Google Benchmark suite" ON)
# The GL tests (label gl) need Mesa's libOSMesa. Missing, configuring fails unless this is OFF:
# a suite that silently lost its GL tests would still look green.
option(TEXSTITCH_GL_TESTS "Build the GL tests (label gl); requires libOSMesa" ON)
option(TEXSTITCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TEXSTITCH_WERROR "Treat warnings as errors" OFF)
# libFuzzer targets for the file parsers (tests/fuzz, docs/fuzzing.md). Needs Clang; builds only
# the stitch and io layers and the fuzzers, instrumented and under ASan + UBSan.
option(TEXSTITCH_FUZZ "Build the libFuzzer targets (Clang) instead of the application" OFF)
if(TEXSTITCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TEXSTITCH_FUZZ needs Clang: configure with CC=clang CXX=clang++")
  endif()
  set(TEXSTITCH_SANITIZE ON CACHE BOOL "" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/third_party)
include(texstitch_warnings)
include(texstitch_dependencies)

# Layers, each depending only on the ones above it:
#   stitch  (glm only: the algorithm, no files, no GL)
#   io      (tinygltf, tinyobjloader, OpenImageIO, nlohmann-json: files in and out)
#   engine  (GL rendering into the current context; never creates one)
#   app     (the texstitch executable: the editor, `texstitch bake` and `texstitch info`)
add_subdirectory(stitch)
add_subdirectory(io)
if(TEXSTITCH_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(engine)
add_subdirectory(app)

if(TEXSTITCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TEXSTITCH_BUILD_BENCH AND NOT TEXSTITCH_SANITIZE)
  add_subdirectory(bench)
endif()
