find_package(SQLite3 REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
add_library(dermadyn_study STATIC study.cpp scheduler.cpp secant_search.cpp analysis.cpp study_file.cpp
  results_store.cpp runner.cpp mpi.cpp report.cpp report_markdown.cpp report_risk.cpp risk.cpp)
target_link_libraries(dermadyn_study PUBLIC dermadyn_cases dermadyn_io dermadyn_fit dermadyn_setups SQLite::SQLite3
  MPI::MPI_CXX fmt::fmt nlohmann_json::nlohmann_json)
dermadyn_fuzz_coverage(dermadyn_study)
