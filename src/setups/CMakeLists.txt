add_library(dermadyn_setups STATIC case_keys.cpp setup.cpp tension_summary.cpp
  single_element.cpp dogbone.cpp indentation.cpp sam.cpp sam_relaxation.cpp sam_impact.cpp)
target_link_libraries(dermadyn_setups PUBLIC dermadyn_solver dermadyn_signal fmt::fmt)
dermadyn_fuzz_coverage(dermadyn_setups)
