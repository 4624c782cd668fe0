#pragma once
/// @file runner.hpp
/// Runs a study into DIR: every case is a sam-impact run in `DIR/cases/<id>/` (case.yaml,
/// history.csv, impactor_force.csv, summary.json) on one thread, and its outcome is committed to
/// DIR/results.sqlite the moment it ends. Cases already in the store are not run again (resume):
/// a stored case must have been run with the same case file, else the study is refused.
/// Locally, `workers` threads each run one case at a time; under MPI, rank 0 coordinates (and
/// runs cases on its own threads) while every other rank asks it for cases (study/mpi.hpp).
/// Results do not depend on the number of workers or ranks: each case is deterministic and the
/// threshold search is a function of the results alone.

#include "solver/run_estimate.hpp"
#include "study/results_store.hpp"
#include "study/scheduler.hpp"

#include <filesystem>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

namespace dermadyn::study {

/// One case handed to a worker.
struct Task {
  CaseSpec spec;
  std::string id;
  std::string case_yaml;
};

/// A result as JSON under the summary.json names (NaN as null): the MPI message.
[[nodiscard]] nlohmann::json result_json(const CaseResult& r);
/// Reads those names (also a summary.json): missing or null numbers are NaN, `ok` defaults
/// to true.
[[nodiscard]] CaseResult result_from_json(const nlohmann::json& j);

/// Runs one case in `out/cases/<id>/` on the calling thread (one OpenMP thread). A run that stops
/// on a numerical failure, or a case file the set-up refuses, gives ok = false and its message.
[[nodiscard]] CaseResult run_task(const std::filesystem::path& out, const Task& task);

/// The scheduler, the store and the progress line behind one lock: what every worker (a local
/// thread, or rank 0 on behalf of a remote rank) goes through.
class Coordinator {
public:
  /// `seconds_per_ms`: the configurations' wall time per simulated ms, by which a matrix is
  /// handed out longest expected case first (Scheduler); empty: in the study's order.
  Coordinator(const StudyDefinition& study, ResultsStore& store, std::ostream& progress,
              std::vector<double> seconds_per_ms = {});
  /// The next case, or nullopt when none can start now.
  [[nodiscard]] std::optional<Task> take();
  /// Stores the result (at once) and tells the scheduler.
  void complete(const Task& task, const CaseResult& result, const std::string& worker);
  /// True when the study is done, or aborted.
  [[nodiscard]] bool finished();
  /// Stops handing out cases (a worker failed outside a case: the store, the disk).
  void abort();
  /// Cases the study needs at most (a matrix: all; a search: its bounds and halvings).
  [[nodiscard]] int planned() const { return scheduler_->planned(); }
  [[nodiscard]] int cases_run() const { return run_; }
  [[nodiscard]] int cases_from_store() const { return from_store_; }
  [[nodiscard]] int skin_failures() const { return failures_; }
  [[nodiscard]] int errors() const { return errors_; }
  /// The longest a worker that has run a case waited at the end of the study: from its last
  /// case's end to now, s (0 before any case ended).
  [[nodiscard]] double idle_tail_s();
  /// Seconds since the coordinator started.
  [[nodiscard]] double elapsed_s() const;

private:
  const StudyDefinition& study_; // not owned
  ResultsStore& store_;          // not owned
  std::ostream& progress_;
  std::mutex mutex_;
  std::optional<Scheduler> scheduler_;
  int run_ = 0;
  int from_store_ = 0;
  int failures_ = 0;
  int errors_ = 0;
  bool aborted_ = false;
  double started_s_;
  std::map<std::string, double> last_end_s_; ///< per worker, since the start
  double expected_done_ = 0.0;               ///< Scheduler::expected_cost of the cases run
};

/// A configuration's model, from its first case (lightest mass, lowest velocity).
struct ConfigurationCost {
  std::string name;
  solver::RunEstimate estimate;
  double first_step_ms;    ///< the stable step of the first cycle
  std::string step_setter; ///< the block whose elements set it (solver::FirstStep::setter)
  double end_time_ms;      ///< the latest end of a case
  /// Wall time of a case that runs to the end time at the first step, on one thread, s.
  [[nodiscard]] double case_to_end_s() const;
  /// Wall time per simulated ms on one thread at the first step, s.
  [[nodiscard]] double seconds_per_ms() const { return case_to_end_s() / end_time_ms; }
};

/// Builds each configuration's first case and runs its first cycle: a refusal by the set-up
/// becomes an InputError at the configuration's line in the study file. Returns each one's
/// size and step, for the estimate the study prints before it starts.
[[nodiscard]] std::vector<ConfigurationCost> check_configurations(const StudyDefinition& study);

/// Refuses (mesh::TooLarge) `workers` cases at once whose models need more than the memory
/// limit together.
void check_workers_memory(const std::vector<ConfigurationCost>& costs, int workers);

/// The lines the study prints before it starts: per configuration its size and the time of a
/// case that runs to the end time, and that time for `cases` cases on `workers` workers.
[[nodiscard]] std::string cost_lines(const std::vector<ConfigurationCost>& costs, int cases,
                                     int workers);
/// Refuses a store whose cases of this study's configurations ran with other case files.
void check_store(const StudyDefinition& study, const ResultsStore& store);

/// Runs `workers` local threads until the study is finished (or, under MPI on rank 0, alongside
/// the remote ranks served by `serve`, which returns when they are done).
void run_workers(Coordinator& coordinator, const std::filesystem::path& out, int workers,
                 const std::string& worker_prefix, const std::function<void()>& serve = {});

} // namespace dermadyn::study
