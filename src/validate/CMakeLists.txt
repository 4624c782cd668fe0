# dermadyn validate: the scoreboard over every validation experiment (above setups/ and study/).
add_library(dermadyn_validate STATIC reference.cpp scoreboard.cpp point_experiments.cpp
  fe_experiments.cpp literature.cpp validate.cpp)
target_link_libraries(dermadyn_validate PUBLIC dermadyn_study dermadyn_cases dermadyn_data dermadyn_io
  dermadyn_point fmt::fmt nlohmann_json::nlohmann_json)
