add_library(dermadyn_material STATIC
  parameter.cpp state.cpp kinematics.cpp ogden_hill.cpp ogden_decoupled.cpp prony.cpp stretch_damage.cpp
  through_thickness.cpp
  qlv_ogden.cpp qlv_ogden_damage.cpp ogden_prony.cpp linear_viscoelastic.cpp
  material.cpp builtin.cpp law_lanes.cpp)
target_link_libraries(dermadyn_material PUBLIC dermadyn_tensor fmt::fmt)
