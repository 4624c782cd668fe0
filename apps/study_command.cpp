/// dermadyn study — runs an impact study (source ch. 8) into DIR, every finished case committed
/// to DIR/results.sqlite at once; the same command resumes a killed study. dermadyn report —
/// writes the study's analyses (thresholds, damage map, injury response) and plots.
///
///   dermadyn new study > study.yaml            # the baseline configuration, threshold mode
///   dermadyn study study.yaml --out baseline   # all cores, one case per worker
///   mpirun -np 8 dermadyn study study.yaml --out baseline
///   dermadyn report baseline                   # baseline/report.md and its PNGs

#include "apps/commands.hpp"
#include "apps/plot_script.hpp"
#include "io/folder_lock.hpp"
#include "study/mpi.hpp"
#include "study/report.hpp"
#include "study/study_file.hpp"

#include <chrono>
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <thread>

namespace dermadyn::apps {
namespace {

struct StudyArgs {
  std::string study_file;
  std::string out;
  int workers = 0;
};

struct ReportArgs {
  std::string dir;
  bool no_plots = false;
  std::string python = "/usr/bin/python3";
};

/// The coordinating process: the store, the checks, the workers (and the other ranks).
int coordinate(const study::StudyDefinition& s, const StudyArgs& a, int workers,
               const study::MpiSession* mpi) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<study::ConfigurationCost> costs = study::check_configurations(s);
  study::check_workers_memory(costs, workers);
  std::filesystem::create_directories(a.out);
  // A second study on the same folder would run the same cases twice: refused.
  const io::FolderLock lock(a.out, "results.lock", "study");
  study::ResultsStore store(std::filesystem::path(a.out) / "results.sqlite");
  study::check_store(s, store);
  store.save_study(s);
  std::vector<double> seconds_per_ms;
  for (const study::ConfigurationCost& c : costs) {
    seconds_per_ms.push_back(c.seconds_per_ms());
  }
  study::Coordinator coordinator(s, store, std::cerr, seconds_per_ms);
  const int ranks = mpi ? mpi->size() : 1;
  fmt::print(stderr,
             "study {}: {} configuration(s), {} mass(es), {} cases, {} of them in the store; "
             "{} worker(s){}\n",
             s.source, s.configurations.size(), s.masses_g.size(),
             s.mode == study::Mode::matrix
                 ? fmt::format("matrix mode: {}", coordinator.planned())
                 : fmt::format("threshold mode: at most {}", coordinator.planned()),
             coordinator.cases_from_store(), workers + ranks - 1,
             mpi ? fmt::format(" ({} on rank 0, one on each of {} other ranks)", workers, ranks - 1)
                 : "");
  fmt::print(stderr, "{}",
             study::cost_lines(costs, coordinator.planned() - coordinator.cases_from_store(),
                               workers + ranks - 1));
  std::function<void()> serve;
  if (mpi) {
    serve = [&] { study::serve_ranks(coordinator, *mpi); };
  }
  study::run_workers(coordinator, a.out, workers, mpi ? "rank0/" : "", serve);
  const double idle = coordinator.idle_tail_s();
  const double run_s = coordinator.elapsed_s();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("study: {} cases run, {} from the store; {} with skin failure, {} stopped on a "
             "numerical failure or an error; {:.1f} s; wrote {}/results.sqlite (next: dermadyn "
             "report {})\n",
             coordinator.cases_run(), coordinator.cases_from_store(), coordinator.skin_failures(),
             coordinator.errors(), wall, a.out, a.out);
  if (coordinator.cases_run() > 0) {
    fmt::print("study: the longest a worker waited at the end: {:.1f} s ({:.1f} % of the {:.1f} "
               "s of running cases)\n",
               idle, 100.0 * idle / std::max(run_s, 1e-9), run_s);
  }
  if (coordinator.errors() > 0) {
    fmt::print(stderr,
               "dermadyn: warning: {} case(s) stopped on a numerical failure: see "
               "cases.csv (ok = 0) after dermadyn report, and their case folders\n",
               coordinator.errors());
  }
  return 0;
}

int run_study(const StudyArgs& a) {
  const study::StudyDefinition s = study::read_study(a.study_file);
  const int cores = std::max(1, int(std::thread::hardware_concurrency()));
  if (!study::launched_by_mpi()) {
    return coordinate(s, a, a.workers > 0 ? a.workers : cores, nullptr);
  }
  const study::MpiSession mpi;
  if (mpi.rank() > 0) {
    study::work_for_rank0(a.out, mpi);
    return 0;
  }
  try {
    return coordinate(s, a, a.workers > 0 ? a.workers : 1, &mpi);
  } catch (const std::exception& e) {
    fmt::print(stderr, "dermadyn: error: {}\n", e.what());
    mpi.abort(2); // the other ranks wait on rank 0
  }
}

int run_report(const ReportArgs& a) {
  const study::ReportFiles r = study::write_report(a.dir);
  fmt::print("report: {} cases; thresholds: {} bracketed, {} below the lowest velocity (it "
             "failed at every one), {} above the highest (no failure); wrote {}\n",
             r.cases, r.thresholds_found, r.below_min, r.above_max, r.markdown.string());
  if (a.no_plots) {
    return 0;
  }
  return run_plot_script(a.python, "plot_study.py", {a.dir}, "the tables and report.md") ? 0 : 1;
}

} // namespace

void add_study_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* cmd = app.add_subcommand("study", "Run an impact study (dermadyn new study)");
  cmd->add_option("study", args->study_file, "study file (.yaml)")->required();
  cmd->add_option("--out", args->out, "study folder: results.sqlite and cases/")->required();
  cmd->add_option("--workers", args->workers,
                  "cases at once on this process (default: all cores; 1 on rank 0 under MPI)")
      ->check(CLI::Range(1, 4096));
  cmd->callback([args, &action] { action = [args] { return run_study(*args); }; });

  auto report = std::make_shared<ReportArgs>();
  CLI::App* rep = app.add_subcommand("report", "Analyse a study folder: tables, plots, report.md");
  rep->add_option("dir", report->dir, "study folder (dermadyn study --out)")->required();
  rep->add_flag("--no-plots", report->no_plots, "tables and report.md only");
  rep->add_option("--python", report->python, "Python with matplotlib (Debian's)");
  rep->callback([report, &action] { action = [report] { return run_report(*report); }; });
}

} // namespace dermadyn::apps
