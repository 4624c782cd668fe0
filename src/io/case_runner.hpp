#pragma once
/// @file case_runner.hpp
/// Runs a loaded case and writes its folder: history.csv (one row per history interval,
/// flushed as it goes), fields.pvd + fields/*.vtu, and summary.json at the end, also when the
/// run stops early.

#include "io/case_file.hpp"

#include <atomic>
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

/// The summary's `end` value: end_time, first_erosion, impactor_stopped, impactor_left,
/// interrupted, failed.
[[nodiscard]] const char* end_reason_key(solver::RunEnd::Reason reason);

/// Runs a case into `out_dir` (a RunFolder: locked against a second run, an earlier run's
/// outputs cleared). `threads` > 0 sets the OpenMP thread count. The first progress line gives
/// the model's size and threads; later ones come once the run has taken more than 2 s. A set
/// `stop` (a signal handler's flag) ends the run after the current cycle with the summary and
/// tables written (end "interrupted"). A write that fails throws OutputError naming the file;
/// what was written before it stays.
CaseOutcome run_case(LoadedCase& loaded, const std::filesystem::path& out_dir, int threads,
                     std::ostream& progress, const std::atomic<bool>* stop = nullptr);

} // namespace dermadyn::io
