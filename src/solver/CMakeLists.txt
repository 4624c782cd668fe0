add_library(dermadyn_solver STATIC hex8.cpp model.cpp rigid_surface.cpp contact.cpp explicit_solver.cpp
            element_set.cpp element_set_lanes.cpp run_estimate.cpp element_states.cpp
            rigid_bodies.cpp boundary_conditions.cpp subcycling.cpp)
target_link_libraries(dermadyn_solver PUBLIC dermadyn_mesh dermadyn_material fmt::fmt OpenMP::OpenMP_CXX)
