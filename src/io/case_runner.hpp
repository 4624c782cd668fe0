#pragma once
/// @file case_runner.hpp
/// Runs a loaded case and writes its folder: history.csv (one row per history interval,
/// flushed as it goes), fields.pvd + fields/*.vtu, and summary.json at the end, also when the
/// run stops early.

#include "io/case_file.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

namespace dermadyn::io {

struct CaseOutcome {
  solver::RunEnd end;
  long cycles;
  double wall_s;
  nlohmann::json summary; ///< what summary.json holds
};

/// The summary's `end` value: end_time, first_erosion, impactor_stopped, impactor_left, failed.
[[nodiscard]] const char* end_reason_key(solver::RunEnd::Reason reason);

/// `threads` > 0 sets the OpenMP thread count. Progress lines go to `progress` once the run has
/// taken more than 2 s of wall time.
CaseOutcome run_case(LoadedCase& loaded, const std::filesystem::path& out_dir, int threads,
                     std::ostream& progress);

} // namespace dermadyn::io
