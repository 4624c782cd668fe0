# Google Benchmark programs. Not tests: speed targets are read from their output.
add_executable(dermadyn_bench bench_material.cpp)
target_link_libraries(dermadyn_bench PRIVATE dermadyn_material benchmark::benchmark)
