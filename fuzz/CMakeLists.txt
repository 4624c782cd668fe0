# libFuzzer harnesses, one per reader: built by the sanitize preset (clang, DERMADYN_FUZZ);
# scripts/fuzz.sh runs them.
foreach(target case material study table store lsdyna specimen)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE dermadyn_study dermadyn_cases dermadyn_io)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
