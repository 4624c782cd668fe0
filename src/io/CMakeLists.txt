add_library(dermadyn_io STATIC input_error.cpp yaml_reader.cpp material_file.cpp point_csv.cpp)
target_link_libraries(dermadyn_io PUBLIC dermadyn_point yaml-cpp fmt::fmt)
