add_library(dermadyn_mesh STATIC mesh.cpp block_generator.cpp dogbone_generator.cpp structured_grid.cpp
  planform.cpp layered_cylinder.cpp size_limit.cpp)
target_link_libraries(dermadyn_mesh PUBLIC dermadyn_tensor fmt::fmt)
