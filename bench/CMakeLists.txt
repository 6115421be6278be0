add_executable(bench_stitch bench_stitch.cpp)
target_link_libraries(bench_stitch PRIVATE texstitch::stitch benchmark::benchmark texstitch_warnings)

add_executable(bench_peak_memory peak_memory.cpp)
target_link_libraries(bench_peak_memory PRIVATE texstitch::stitch texstitch_warnings)
