find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOXML)
add_library(dermadyn_io STATIC input_error.cpp yaml_reader.cpp material_file.cpp point_csv.cpp
  case_file.cpp case_runner.cpp field_writer.cpp table_csv.cpp output_file.cpp run_folder.cpp
  folder_lock.cpp body_surface.cpp erosion_watch.cpp history_file.cpp lsdyna_card.cpp
  lsdyna_deck.cpp lsdyna_rigid_shells.cpp lsdyna_keywords.cpp lsdyna_units.cpp lsdyna_tables.cpp
  lsdyna_materials.cpp lsdyna_shape_fit.cpp lsdyna_import.cpp deck_case.cpp
  lsdyna_tags.cpp)
target_link_libraries(dermadyn_io PUBLIC dermadyn_point dermadyn_setups yaml-cpp fmt::fmt
  nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
