# libFuzzer targets (docs/fuzzing.md): the glTF/GLB scene loader, the Assimp scene loader (FBX,
# Collada, 3DS), the project parser and the image
# path (decode, then prepare as a detail). Each reads its seed corpus from corpus/<name>.
foreach(target gltf project image assimp)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE texstitch::io texstitch::stitch texstitch_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
