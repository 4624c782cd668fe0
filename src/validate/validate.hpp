#pragma once
/// @file validate.hpp
/// `dermadyn validate`: runs every validation experiment of the reference data for each skin
/// material and writes the scoreboard (scoreboard.md, scoreboard.json, the runs' folders and
/// the curves the plots read). It is the judge of every model change: run it before and after.
///
///   dermadyn validate --quick --out val          # one material, coarse meshes (< 3 min)
///   dermadyn validate --out val                  # the three built-in sets, default meshes
///   dermadyn validate --material my-skin.yaml --study six --out val

#include "validate/scoreboard.hpp"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace dermadyn::validate {

struct ValidateOptions {
  std::vector<std::string> materials; ///< set names or files; empty: the three built-in sets
  std::string muscle = "muscle";      ///< the sub-system's muscle (set or file)
  bool quick = false;                 ///< coarse meshes; one material (the first)
  std::filesystem::path study_dir;    ///< empty: no literature rows
  std::filesystem::path out;
  int jobs = 2;    ///< experiments at once
  int threads = 1; ///< OpenMP threads per FE run
};

/// The materials the options name, as validated names (files made absolute); throws
/// io::InputError or std::invalid_argument for an unknown set or an unreadable file, before
/// any run.
[[nodiscard]] std::vector<std::string> resolve_materials(const ValidateOptions& o);

/// The scoreboard's name and folder of each material: a set's name or a file's stem, made
/// unique by -2, -3, ... (a/skin.yaml and b/skin.yaml: skin, skin-2).
[[nodiscard]] std::vector<std::string> material_labels(const std::vector<std::string>& materials);

/// Runs everything and writes the scoreboard (also when rows failed). Progress lines go to
/// `progress`. Throws only for bad options (before any run) or an unwritable output folder.
[[nodiscard]] Scoreboard run_validation(const ValidateOptions& o, std::ostream& progress);

} // namespace dermadyn::validate
