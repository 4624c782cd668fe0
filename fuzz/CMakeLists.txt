# libFuzzer harnesses, one per reader (cmake --preset fuzz; scripts/fuzz.sh runs them).
foreach(target case material study table store lsdyna)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE dermadyn_study dermadyn_cases dermadyn_io)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
