# Inverse-FE calibration: fits that run the solver through cases (the muscle from the
# sub-system's relaxation). Above cases and fit, so that fit needs no solver.
add_library(dermadyn_calibrate STATIC muscle_fit.cpp)
target_link_libraries(dermadyn_calibrate PUBLIC dermadyn_fit dermadyn_cases fmt::fmt)
