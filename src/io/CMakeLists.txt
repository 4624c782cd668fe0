# File formats and their checks: YAML, material files, CSV tables, outputs written whole, run
# folders, LS-DYNA cards and keyword text. Below the set-ups: no solver, no VTK.
add_library(dermadyn_io STATIC input_error.cpp yaml_reader.cpp material_file.cpp point_csv.cpp
  table_csv.cpp table_checks.cpp output_file.cpp run_folder.cpp folder_lock.cpp lsdyna_card.cpp
  lsdyna_keywords.cpp lsdyna_units.cpp lsdyna_tags.cpp specimen_file.cpp)
target_link_libraries(dermadyn_io PUBLIC dermadyn_point dermadyn_data yaml-cpp fmt::fmt)
dermadyn_fuzz_coverage(dermadyn_io)
