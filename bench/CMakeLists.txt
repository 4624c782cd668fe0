# Google Benchmark programs. Not tests: speed targets are read from their output.
add_executable(dermadyn_bench bench_material.cpp)
target_link_libraries(dermadyn_bench PRIVATE dermadyn_material benchmark::benchmark)
add_executable(dermadyn_bench_solver bench_solver.cpp)
target_link_libraries(dermadyn_bench_solver PRIVATE dermadyn_solver benchmark::benchmark)
