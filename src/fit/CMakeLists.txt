add_library(dermadyn_fit STATIC lab_curve.cpp tangent.cpp optimizer.cpp qlv_fit.cpp uncertainty.cpp record_errors.cpp specimens.cpp
  damage_fit.cpp compression_fit.cpp weibull_fit.cpp weibull_aft.cpp synthesize.cpp)
target_link_libraries(dermadyn_fit PUBLIC dermadyn_io dermadyn_point NLopt::nlopt fmt::fmt
  OpenMP::OpenMP_CXX)
