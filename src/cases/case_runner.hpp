#pragma once
/// @file case_runner.hpp
/// Runs a loaded case and writes its folder: history.csv (one row per history interval,
/// flushed as it goes), fields.pvd + fields/*.vtu, and summary.json at the end, also when the
/// run stops early.

#include "cases/case_file.hpp"

#include <atomic>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

namespace dermadyn::cases {

struct CaseOutcome {
  solver::RunEnd end;
  long cycles;
  double wall_s;
  nlohmann::json summary; ///< what summary.json holds
};

/// Above these a run is numerically suspect: it says so in its progress line, on stderr at the
/// end and in summary.json (`warnings`, `numerically_suspect`). Hourglass energy past 10 % of
/// the internal energy (before any erosion) is the usual limit for one-point elements (LS-DYNA
/// users' rule of thumb, and the one the source applied); an energy balance error past 10 % of
/// the energies means the run does not conserve what it should.
inline constexpr double kHourglassWarning = 0.1;
inline constexpr double kEnergyBalanceWarning = 0.1;
/// Below this much estimated work per cycle on one thread (solver::RunEstimate), a run whose
/// threads are not given runs on one: on the 2-core dev machine (2026-12-18, OMP_WAIT_POLICY
/// passive, 1 against 2 threads, two runs each) the 1,200-element indentation (0.40 ms per
/// cycle) and the 896-element dogbone (0.30 ms) ran 0.92x and 0.79x as fast on two, the
/// 3,366-element indentation (1.1 ms) 1.13x, the 4,416-element dogbone (1.5 ms) 1.4x and the
/// 1,080-element selective impact 1.4x (docs/performance.md).
inline constexpr double kParallelMinCycleS = 0.8e-3;
/// A run whose start-of-run estimate passes this many seconds says so before it goes on.
inline constexpr double kLongRunWarningS = 600.0;

/// A summary.json figure: the number, 1 or 0 for a flag (a boolean such as `failed`), NaN when
/// the key is missing or null.
[[nodiscard]] double summary_number(const nlohmann::json& summary, const char* key);

/// Whether a set-up's summary key is a flag, written as a JSON boolean: `failed` and any
/// `*_failed`.
[[nodiscard]] bool is_flag_key(const std::string& key);

/// The summary's `end` value: end_time, first_erosion, impactor_stopped, impactor_left,
/// interrupted, failed.
[[nodiscard]] const char* end_reason_key(solver::RunEnd::Reason reason);

/// Runs a case into `out_dir` (a io::RunFolder: locked against a second run, an earlier run's
/// outputs cleared). `threads` > 0 sets the OpenMP thread count; 0 takes one below
/// kParallelMinCycleS of work per cycle, else the process's default. The first progress line gives
/// the model's size and threads; later ones come once the run has taken more than 2 s. A set
/// `stop` (a signal handler's flag) ends the run after the current cycle with the summary and
/// tables written (end "interrupted"). A write that fails throws io::OutputError naming the file;
/// what was written before it stays.
CaseOutcome run_case(LoadedCase& loaded, const std::filesystem::path& out_dir, int threads,
                     std::ostream& progress, const std::atomic<bool>* stop = nullptr);

} // namespace dermadyn::cases
