# Unit and verification tests. Label "fast": the default set, also run under ASan+UBSan.
# Label "slow": long validation runs (ctest -L slow).
include(GoogleTest)

add_executable(dermadyn_tests
  tensor_test.cpp fast_math_test.cpp ogden_hill_test.cpp prony_test.cpp qlv_ogden_damage_test.cpp
  qlv_verification_test.cpp other_laws_test.cpp lanes_test.cpp point_driver_test.cpp
  material_file_test.cpp mesh_test.cpp hex8_test.cpp solver_test.cpp contact_test.cpp case_test.cpp table_csv_test.cpp
  data_test.cpp fit_test.cpp sam_test.cpp study_test.cpp validate_test.cpp size_limit_test.cpp
  field_writer_test.cpp through_thickness_test.cpp lsdyna_deck_test.cpp risk_test.cpp
  lsdyna_import_test.cpp setup_keys_test.cpp reduce_test.cpp thin_test.cpp
  uncertainty_test.cpp record_errors_test.cpp subcycling_test.cpp element_states_test.cpp)
target_include_directories(dermadyn_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dermadyn_tests PRIVATE dermadyn_cases dermadyn_calibrate dermadyn_io dermadyn_solver dermadyn_data dermadyn_fit dermadyn_study dermadyn_validate
  GTest::gtest_main)
target_compile_definitions(dermadyn_tests PRIVATE
  DERMADYN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(dermadyn_tests PROPERTIES LABELS fast DISCOVERY_TIMEOUT 60)

# The LS-DYNA user material (Fortran) against the C++ law: its own program, so the main test
# program links no Fortran runtime.
add_executable(dermadyn_umat_tests umat_test.cpp)
target_include_directories(dermadyn_umat_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dermadyn_umat_tests PRIVATE dermadyn_io dermadyn_umat_skin GTest::gtest_main)
gtest_discover_tests(dermadyn_umat_tests PROPERTIES LABELS fast DISCOVERY_TIMEOUT 60)

include(cli_tests.cmake)

# A fresh build folder (CI's) has no timings of earlier runs, so ctest would start the long
# tests in declaration order, some of them last. The timings of the slow ones, measured here
# (tests/ctest_costs/<build folder>.txt, CTest's cost format), start them first.
get_filename_component(build_name ${CMAKE_BINARY_DIR} NAME)
set(measured_costs ${CMAKE_CURRENT_SOURCE_DIR}/ctest_costs/${build_name}.txt)
set(cost_data ${CMAKE_BINARY_DIR}/Testing/Temporary/CTestCostData.txt)
if(EXISTS ${measured_costs} AND NOT EXISTS ${cost_data})
  configure_file(${measured_costs} ${cost_data} COPYONLY)
endif()
