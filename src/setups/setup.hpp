#pragma once
/// @file setup.hpp
/// A lab or field set-up: its case keys and how it builds a model from them, with the
/// quantities it adds to the history and the summary.

#include "setups/case_keys.hpp"
#include "solver/explicit_solver.hpp"

#include <functional>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace dermadyn::setups {

/// Set-up quantities added to each history row.
struct Probe {
  std::vector<std::string> columns; ///< names with units, e.g. "eng_stress_MPa"
  std::function<std::vector<double>(const solver::ExplicitSolver&, const solver::HistoryRow&)>
      values;
};

using SummaryEntries = std::vector<std::pair<std::string, double>>;

/// Rows of values along a line of nodes (a deformed contour), captured at the last history row
/// before the first erosion (or at the last row when nothing erodes); the runner writes them
/// to `DIR/<name>.csv`.
struct Profile {
  std::string name;
  std::vector<std::string> columns; ///< names with units
  std::function<std::vector<std::vector<double>>(const solver::ExplicitSolver&)> rows;
};

/// A table derived from the whole history (a filtered signal), written by the runner to
/// `DIR/<name>.csv` at the end of the run.
struct SeriesTable {
  std::string name;
  std::vector<std::string> columns; ///< names with units
  std::vector<std::vector<double>> rows;
};

/// What a built set-up hands to the runner.
struct SetupRun {
  solver::Model model;
  Probe probe;
  /// Set-up summary keys from the history times and all probe rows (in history order).
  std::function<SummaryEntries(const std::vector<double>& times_ms,
                               const std::vector<std::vector<double>>& rows)>
      summary;
  std::optional<Profile> profile;
  /// Tables from the history times and probe rows (empty: none).
  std::function<std::vector<SeriesTable>(const std::vector<double>& times_ms,
                                         const std::vector<std::vector<double>>& rows)>
      tables;
};

struct Setup {
  std::string_view name;
  std::string_view description;
  std::string_view reference; ///< the figure or standard it reproduces
  std::vector<CaseKey> keys;  ///< the set-up's own keys
  std::function<SetupRun(const CaseValues&, material::Material)> build;
  /// Defaults of the common keys that differ for this set-up (key, value).
  std::vector<std::pair<std::string_view, std::string_view>> common_defaults = {};
};

/// The solver and output keys common to every set-up, typed (their key table is in setup.cpp;
/// the solver controls' defaults are case_controls()'s).
struct CommonKeys {
  double time_step_safety = 0.0;
  std::string hourglass_form;      ///< viscous | stiffness
  std::string element_formulation; ///< one-point | selective-reduced
  std::string formulation_blocks;  ///< all, or block names separated by commas
  double hourglass_coefficient = 0.0;
  double bulk_viscosity_linear = 0.0;
  double bulk_viscosity_quadratic = 0.0;
  bool end_at_first_erosion = false;
  double history_interval_ms = 0.0;
  long subcycle_max = 1;          ///< 1 (off), 2 or 4
  double field_interval_ms = 0.0; ///< 0: no VTU frames
  std::string material_normal;    ///< layer, or x,y,z
};

/// The solver controls a case starts from, the one source of the common keys' defaults: the
/// solver's own defaults (solver::Controls), except that a case ends at the first erosion (the
/// open wound it predicts), where an imported LS-DYNA deck runs on to its end time.
[[nodiscard]] solver::Controls case_controls();
/// The common keys' values of a checked case.
[[nodiscard]] CommonKeys common_keys(const CaseValues& values);

/// Every set-up, in the order `dermadyn new` lists them.
[[nodiscard]] const std::vector<Setup>& setups();
/// Throws std::invalid_argument listing the known set-ups.
[[nodiscard]] const Setup& find_setup(std::string_view name);
/// `setup`, `material`, the set-up's keys, then the solver and output keys common to all.
[[nodiscard]] std::vector<CaseKey> all_keys(const Setup& setup);
/// What the common keys set in `model`: its solver controls, and its material normals (key
/// material_normal: none for `layer`, one direction for every element for `x,y,z`, which the
/// solver normalises); throws material::InvalidParameter naming the key for anything else or a
/// zero direction.
void apply_common_keys(const CaseValues& values, solver::Model& model);

/// The names of a comma-separated list, each trimmed of spaces ("a, b" -> a, b; "" -> one
/// empty name, which the caller refuses as it refuses any unknown one).
[[nodiscard]] std::vector<std::string> split_names(const std::string& list);
/// Refuses (material::InvalidParameter on `key`) a name in `listed` that is not a block of
/// `mesh`; the message offers `keyword` (the key's other value, e.g. all) and the block names.
void check_block_names(const mesh::Mesh& mesh, const std::string& key,
                       const std::vector<std::string>& listed, const std::string& keyword);
/// Checks the controls against the built model: every `formulation_blocks` name is a block
/// (material::InvalidParameter on that key).
void check_controls(const solver::Model& model);

} // namespace dermadyn::setups
