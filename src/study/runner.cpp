#include "study/runner.hpp"

#include "cases/case_file.hpp"
#include "cases/case_runner.hpp"
#include "io/output_file.hpp"
#include "mesh/size_limit.hpp"
#include "study/analysis.hpp"
#include "study/study_file.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace dermadyn::study {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// A number of the JSON, NaN when missing or null.
std::string duration_text(double s) {
  if (s < 90.0) {
    return fmt::format("{:.0f} s", s);
  }
  return s < 5400.0 ? fmt::format("{:.1f} min", s / 60.0) : fmt::format("{:.1f} h", s / 3600.0);
}

/// The first line where two case files differ, for the refusal message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream x(a);
  std::istringstream y(b);
  std::string la;
  std::string lb;
  while (true) {
    const bool ga = bool(std::getline(x, la));
    const bool gb = bool(std::getline(y, lb));
    if (!ga && !gb) {
      return "";
    }
    if (la != lb) {
      return fmt::format("stored '{}', now '{}'", la.substr(0, la.find("  #")),
                         lb.substr(0, lb.find("  #")));
    }
  }
}

} // namespace

nlohmann::json result_json(const CaseResult& r) {
  const auto real = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  return {{"ok", r.ok},
          {"message", r.message},
          {"end", r.end},
          {"failed", r.failed},
          {"max_damage", real(r.max_damage)},
          {"failure_time_ms", real(r.failure_time_ms)},
          {"max_skin_displacement_mm", real(r.max_skin_displacement_mm)},
          {"edge_max_stretch", real(r.edge_max_stretch)},
          {"peak_force_N", real(r.peak_force_N)},
          {"impactor_rebound_m_s", real(r.impactor_rebound_m_s)},
          {"hourglass_to_internal", real(r.hourglass_to_internal)},
          {"energy_balance_error_max", real(r.energy_balance_error)},
          {"cycles", r.cycles},
          {"elements", r.elements},
          {"wall_s", r.wall_s}};
}

CaseResult result_from_json(const nlohmann::json& j) {
  CaseResult r;
  r.ok = j.value("ok", true);
  r.message = j.value("message", "");
  r.end = j.value("end", "");
  r.failed = cases::summary_number(j, "failed") > 0.5;
  r.max_damage = cases::summary_number(j, "max_damage");
  r.failure_time_ms = cases::summary_number(j, "failure_time_ms");
  r.max_skin_displacement_mm = cases::summary_number(j, "max_skin_displacement_mm");
  r.edge_max_stretch = cases::summary_number(j, "edge_max_stretch");
  r.peak_force_N = cases::summary_number(j, "peak_force_N");
  r.impactor_rebound_m_s = cases::summary_number(j, "impactor_rebound_m_s");
  r.hourglass_to_internal = cases::summary_number(j, "hourglass_to_internal");
  r.energy_balance_error = cases::summary_number(j, "energy_balance_error_max");
  r.cycles = j.value("cycles", 0L);
  r.elements = j.value("elements", 0L);
  r.wall_s = j.value("wall_s", 0.0);
  return r;
}

CaseResult run_task(const std::filesystem::path& out, const Task& task) {
  const std::filesystem::path dir = out / "cases" / task.id;
  const std::filesystem::path file = dir / "case.yaml";
  CaseResult r;
  try {
    std::filesystem::create_directories(dir);
    io::write_file(file, task.case_yaml);
    cases::LoadedCase loaded = cases::load_case(file.string());
    std::ostream quiet(nullptr);
    const cases::CaseOutcome o = cases::run_case(loaded, dir, 1, quiet);
    r = result_from_json(o.summary);
    r.ok = o.end.reason != solver::RunEnd::Reason::failed;
  } catch (const std::exception& e) {
    // Not the model's answer (memory, a full disk, a bad case text): stored as an error, so
    // that the report lists it and a resumed study runs it again (Coordinator).
    r.ok = false;
    r.end = kErrorEnd;
    r.message = e.what();
  }
  return r;
}

Coordinator::Coordinator(const StudyDefinition& study, ResultsStore& store, std::ostream& progress,
                         std::vector<double> seconds_per_ms)
    : study_(study), store_(store), progress_(progress), started_s_(now_s()) {
  std::map<std::string, CaseResult> known;
  for (auto& [id, c] : store.cases()) {
    if (c.result.end != kErrorEnd) { // an error is retried; a numerical failure is a result
      known.emplace(id, c.result);
    }
  }
  scheduler_.emplace(study, std::move(known), std::move(seconds_per_ms));
  const std::vector<CaseRow> stored = study_rows(study, scheduler_->results());
  from_store_ = int(stored.size());
  failures_ = int(std::count_if(stored.begin(), stored.end(), [](const CaseRow& row) {
    return row.result.ok && row.result.failed;
  }));
}

std::optional<Task> Coordinator::take() {
  const std::lock_guard lock(mutex_);
  const std::optional<CaseSpec> c = scheduler_->next();
  if (!c) {
    return std::nullopt;
  }
  return Task{*c, case_id(study_, *c), case_file_text(study_, *c)};
}

void Coordinator::complete(const Task& task, const CaseResult& r, const std::string& worker) {
  const std::lock_guard lock(mutex_);
  store_.commit(task.id, {study_.configurations[std::size_t(task.spec.configuration)].name,
                          task.spec.mass_g, task.spec.velocity_m_s, task.case_yaml, r, worker});
  scheduler_->record(task.spec, r);
  ++run_;
  failures_ += r.ok && r.failed;
  errors_ += !r.ok;
  const double elapsed = now_s() - started_s_;
  last_end_s_[worker] = elapsed;
  const int remaining = std::max(0, scheduler_->planned() - from_store_ - run_);
  // A matrix's ETA by expected cost (its longest cases run first, so a count would overstate
  // it): the wall time per unit of expected cost so far, times the expected cost left.
  expected_done_ += scheduler_->expected_cost(task.spec);
  const double eta = study_.mode == Mode::matrix
                         ? elapsed / expected_done_ * scheduler_->expected_cost_left()
                         : elapsed / run_ * remaining;
  const std::string outcome =
      !r.ok ? fmt::format("ERROR: {}", r.message)
            : (r.failed ? fmt::format("skin failed at {:.3g} ms", r.failure_time_ms)
                        : fmt::format("no failure, max damage {:.3g}", r.max_damage));
  progress_ << fmt::format("[{} run, {} from store, {} skin failures, {} errors; ETA {}{}] {}: "
                           "{} ({:.1f} s)\n",
                           run_, from_store_, failures_, errors_,
                           study_.mode == Mode::threshold ? "at most " : "", duration_text(eta),
                           task.id, outcome, r.wall_s);
  progress_.flush();
}

double Coordinator::idle_tail_s() {
  const std::lock_guard lock(mutex_);
  const double now = now_s() - started_s_;
  double longest = 0.0;
  for (const auto& [worker, end] : last_end_s_) {
    longest = std::max(longest, now - end);
  }
  return longest;
}

double Coordinator::elapsed_s() const {
  return now_s() - started_s_;
}

bool Coordinator::finished() {
  const std::lock_guard lock(mutex_);
  return aborted_ || scheduler_->finished();
}

void Coordinator::abort() {
  const std::lock_guard lock(mutex_);
  aborted_ = true;
}

void check_store(const StudyDefinition& study, const ResultsStore& store) {
  for (const auto& [id, stored] : store.cases()) {
    for (int k = 0; k < int(study.configurations.size()); ++k) {
      if (study.configurations[std::size_t(k)].name != stored.configuration) {
        continue;
      }
      const std::string now = case_file_text(study, {k, stored.mass_g, stored.velocity_m_s});
      if (now != stored.case_yaml) {
        throw io::InputError(
            study.source, study.configurations[std::size_t(k)].line,
            fmt::format("configurations[{}]", k),
            "the case files of the results already in the store (run with a new --out, or the "
            "study file that made them)",
            fmt::format("case {} changed: {}", id, first_difference(stored.case_yaml, now)));
      }
    }
  }
}

double ConfigurationCost::case_to_end_s() const {
  return solver::RunEstimate::cycles(end_time_ms, first_step_ms) * estimate.seconds_per_cycle(1);
}

std::vector<ConfigurationCost> check_configurations(const StudyDefinition& study) {
  const std::filesystem::path probe =
      std::filesystem::temp_directory_path() / fmt::format("dermadyn-study-check-{}", getpid());
  std::filesystem::create_directories(probe);
  const std::filesystem::path file = probe / "case.yaml";
  std::vector<ConfigurationCost> costs;
  for (int k = 0; k < int(study.configurations.size()); ++k) {
    std::ofstream(file) << case_file_text(study,
                                          {k, study.masses_g.front(), study.velocity_min_m_s});
    try {
      const cases::LoadedCase loaded = cases::load_case(file.string());
      const solver::Model& model = loaded.run.model;
      const solver::FirstStep step = solver::first_step(model);
      costs.push_back({study.configurations[std::size_t(k)].name, solver::estimate_run(model),
                       step.step_ms, step.setter(), model.controls.end_time_ms});
    } catch (const io::InputError& e) {
      std::filesystem::remove_all(probe);
      // The case file's error at the study's line for the configuration.
      throw io::InputError(study.source, study.configurations[std::size_t(k)].line,
                           fmt::format("configurations[{}] ({}) {}", k,
                                       study.configurations[std::size_t(k)].name, e.key()),
                           e.expected(), e.found());
    }
  }
  std::filesystem::remove_all(probe);
  return costs;
}

void check_workers_memory(const std::vector<ConfigurationCost>& costs, int workers) {
  solver::RunEstimate largest;
  for (const ConfigurationCost& c : costs) {
    if (c.estimate.memory_bytes > largest.memory_bytes) {
      largest = c.estimate;
    }
  }
  // One process: its base once, a model per worker.
  mesh::check_bytes(
      fmt::format("{} worker(s), each with the largest configuration's model (--workers)", workers),
      workers * largest.elements,
      mesh::kBaseBytes + workers * (largest.memory_bytes - mesh::kBaseBytes), false);
}

std::string cost_lines(const std::vector<ConfigurationCost>& costs, int cases, int workers) {
  std::string text;
  double slowest = 0.0;
  for (const ConfigurationCost& c : costs) {
    text += fmt::format("  {}: {:.0f} elements ({:.0f} selectively reduced), about {:.2g} GiB; "
                        "first step {:.3g} ms{}: about {} of wall time per simulated ms on one "
                        "thread, {} for a case that runs to t = {:g} ms\n",
                        c.name, c.estimate.elements, c.estimate.selective_elements,
                        c.estimate.memory_bytes / mesh::kGiB, c.first_step_ms,
                        c.step_setter.empty() ? "" : fmt::format(" (set by the {})", c.step_setter),
                        solver::readable_duration(c.seconds_per_ms()),
                        solver::readable_duration(c.case_to_end_s()), c.end_time_ms);
    slowest = std::max(slowest, c.case_to_end_s());
  }
  text += fmt::format("  {} case(s) on {} worker(s): at most about {} if every case ran to the "
                      "end time at the first step (impacts that stop or fail end sooner; the "
                      "progress lines' ETA follows the cases run)\n",
                      cases, workers,
                      solver::readable_duration(slowest * std::ceil(double(cases) / workers)));
  return text;
}

void run_workers(Coordinator& coordinator, const std::filesystem::path& out, int workers,
                 const std::string& worker_prefix, const std::function<void()>& serve) {
  std::vector<std::thread> threads;
  std::exception_ptr failure;
  std::mutex failure_mutex;
  for (int w = 0; w < workers; ++w) {
    threads.emplace_back([&, w] {
      try {
        const std::string name = fmt::format("{}thread{}", worker_prefix, w);
        while (!coordinator.finished()) {
          const std::optional<Task> task = coordinator.take();
          if (!task) { // every open search waits on a case in flight
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            continue;
          }
          coordinator.complete(*task, run_task(out, *task), name);
        }
      } catch (...) {
        coordinator.abort(); // the others stop after their case
        const std::lock_guard lock(failure_mutex);
        failure = std::current_exception();
      }
    });
  }
  if (serve) {
    serve();
  }
  for (std::thread& t : threads) {
    t.join();
  }
  if (failure) {
    std::rethrow_exception(failure);
  }
}

} // namespace dermadyn::study
