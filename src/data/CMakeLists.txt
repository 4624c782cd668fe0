# The filters alone (no I/O): the set-ups filter impactor forces with them.
add_library(dermadyn_signal STATIC second_order_sections.cpp cfc_filter.cpp butterworth.cpp)
target_include_directories(dermadyn_signal PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dermadyn_signal PUBLIC fmt::fmt)
add_library(dermadyn_data STATIC interpolate.cpp tension_metrics.cpp corridor.cpp nrmse.cpp
  iso18571.cpp rank_sum.cpp reduce.cpp thin.cpp noise_sd.cpp)
target_link_libraries(dermadyn_data PUBLIC dermadyn_signal fmt::fmt)
