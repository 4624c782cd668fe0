add_library(dermadyn_tensor STATIC tensor.cpp lanes.cpp)
target_include_directories(dermadyn_tensor PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dermadyn_tensor PUBLIC Eigen3::Eigen)
