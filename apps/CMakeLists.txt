add_executable(dermadyn main.cpp point_command.cpp material_command.cpp new_command.cpp
  run_command.cpp export_command.cpp data_command.cpp reduce_command.cpp fit_command.cpp fit_common.cpp fit_qlv_command.cpp fit_report.cpp plot_script.cpp study_command.cpp
  validate_command.cpp risk_command.cpp import_command.cpp)
target_include_directories(dermadyn PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dermadyn PRIVATE dermadyn_cases dermadyn_calibrate dermadyn_io dermadyn_data dermadyn_fit dermadyn_study dermadyn_validate CLI11::CLI11)
target_compile_definitions(dermadyn PRIVATE DERMADYN_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
