# Cases: case files read into set-up models, the run loop with its history, summary and VTU
# fields, and LS-DYNA decks to and from models. Above the set-ups and the file formats.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOXML)
add_library(dermadyn_cases STATIC case_file.cpp case_runner.cpp field_writer.cpp body_surface.cpp
  erosion_watch.cpp history_file.cpp lsdyna_deck.cpp lsdyna_rigid_shells.cpp lsdyna_tables.cpp
  lsdyna_materials.cpp lsdyna_shape_fit.cpp lsdyna_import.cpp deck_case.cpp)
target_link_libraries(dermadyn_cases PUBLIC dermadyn_io dermadyn_setups fmt::fmt
  nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
dermadyn_fuzz_coverage(dermadyn_cases)
