add_library(dermadyn_point STATIC path.cpp driver.cpp)
target_link_libraries(dermadyn_point PUBLIC dermadyn_material)
