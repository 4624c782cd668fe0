#include "cases/case_runner.hpp"

#include "cases/erosion_watch.hpp"
#include "cases/field_writer.hpp"
#include "cases/history_file.hpp"
#include "io/output_file.hpp"
#include "io/run_folder.hpp"
#include "mesh/size_limit.hpp"
#include "solver/run_estimate.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <set>

namespace dermadyn::cases {
namespace {

using Clock = std::chrono::steady_clock;

void write_profile(io::RunFolder& folder, const std::string& name,
                   const std::vector<std::string>& columns,
                   const std::vector<std::vector<double>>& rows) {
  folder.record(name);
  io::OutputFile out(folder.dir() / name);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    out << (i ? "," : "") << columns[i];
  }
  out << '\n';
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      out << (i ? "," : "") << fmt::format("{:.9g}", row[i]);
    }
    out << '\n';
  }
  out.commit();
}

/// The start-of-run estimate: cycles to the end time at the first step and the wall time
/// they take at the measured throughputs, with a warning above kLongRunWarningS. An estimate,
/// not a bound: the step shrinks as the tissue stiffens (a single element pulled to failure
/// took 2.2 times the cycles), and most runs end before the end time.
std::string cost_line(std::string_view setup, double end_ms, double step_ms, double cycles,
                      double wall_s, int threads) {
  std::string line =
      fmt::format("{}: first step {:.3g} ms: about {:.0f} cycles to t = {:g} ms "
                  "at that step, about {} on {} thread(s) (more if the step "
                  "shrinks as the tissue stiffens, less if the run ends sooner)\n",
                  setup, step_ms, cycles, end_ms, solver::readable_duration(wall_s), threads);
  if (wall_s > kLongRunWarningS) {
    line += fmt::format("{}: WARNING a long run: about {} (over {}); a coarser mesh or more "
                        "threads shorten it, Ctrl-C ends it with what it has written\n",
                        setup, solver::readable_duration(wall_s),
                        solver::readable_duration(kLongRunWarningS));
  }
  return line;
}

double finite_or_nan(double v) {
  return std::isfinite(v) ? v : NAN;
}

/// Which block sets the first step and how far each of the others could step, smallest
/// first: what decides whether subcycling a block would pay. Empty for a single block.
std::string block_step_line(std::string_view setup, const std::vector<solver::BlockStep>& blocks) {
  if (blocks.size() < 2) {
    return {};
  }
  const std::vector<solver::BlockStep> steps = solver::smallest_step_first(blocks);
  std::string line = fmt::format("{}: the step each block allows in the first cycle:", setup);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const solver::BlockStep& b = steps[i];
    line += fmt::format("{} {} {:.3g} ms", i == 0 ? "" : ",", b.block, b.stable_ms);
    if (i > 0 && std::isfinite(b.stable_ms)) {
      line += fmt::format(" ({:.3g}x)", b.stable_ms / steps.front().stable_ms);
    }
  }
  return line + "\n";
}

/// What the run's history rows leave for the summary and the set-up's tables.
struct RunRecord {
  std::vector<double> times;
  std::vector<std::vector<double>> probes;
  std::vector<std::pair<double, double>> balance; ///< (error, scale) per row
  std::vector<std::vector<double>> profile_rows;  ///< at the last row before any erosion
  double hourglass_ratio = NAN;                   ///< at the last row before any erosion
  solver::HistoryRow last{};
  double estimated_cycles = NAN;
  double estimated_wall = NAN;
};

/// The first progress line: the model's size, threads and OpenMP wait policy.
std::string start_line(const LoadedCase& loaded, const solver::RunEstimate& estimate,
                       bool one_thread_chosen, const char* wait_policy) {
  const solver::Model& m = loaded.run.model;
  return fmt::format(
      "{}: {} elements ({} selectively reduced), {} nodes, about {:.2g} GiB; "
      "{} thread(s){}, OpenMP waiting {}\n",
      loaded.setup->name, m.mesh.element_count(), estimate.selective_elements, m.mesh.node_count(),
      estimate.memory_bytes / mesh::kGiB, omp_get_max_threads(),
      one_thread_chosen ? fmt::format(" (a cycle of about {:.2g} ms of work: more do not "
                                      "pay below {:g} ms; --threads N sets them)",
                                      1e3 * estimate.seconds_per_cycle(1), 1e3 * kParallelMinCycleS)
                        : std::string(),
      wait_policy != nullptr ? wait_policy : "as the runtime's default");
}

/// A progress line: time, cycle, step, ETA, how near the first erosion, hourglass warning.
std::string progress_line(const solver::HistoryRow& row, double end_ms, double elapsed_s,
                          const std::string& erosion, double hourglass_ratio) {
  const double eta = row.time_ms > 0.0 ? elapsed_s * (end_ms - row.time_ms) / row.time_ms : 0.0;
  const std::string hourglass =
      hourglass_ratio > kHourglassWarning
          ? fmt::format(", WARNING hourglass/internal energy {:.2g} (over {:g})", hourglass_ratio,
                        kHourglassWarning)
          : std::string();
  return fmt::format("t = {:.4g} / {:.4g} ms, cycle {}, dt = {:.3g} ms, ETA {:.0f} s{}{}\n",
                     row.time_ms, end_ms, row.cycle, row.time_step_ms, eta, erosion, hourglass);
}

/// The largest balance error once the energies are past 1 % of their final size (the first
/// rows divide round-off by round-off).
double worst_balance(const RunRecord& r) {
  double worst = 0.0;
  for (const auto& [error, scale] : r.balance) {
    if (scale >= 0.01 * r.last.energy.scale()) {
      worst = std::max(worst, error);
    }
  }
  return worst;
}

/// The limits a numerically suspect run passes (kHourglassWarning, kEnergyBalanceWarning).
std::vector<std::string> numerical_warnings(const LoadedCase& loaded, double hourglass_ratio,
                                            double balance) {
  std::vector<std::string> warnings;
  if (hourglass_ratio > kHourglassWarning) {
    const bool viscous = loaded.run.model.controls.hourglass_form == solver::HourglassForm::viscous;
    warnings.push_back(fmt::format(
        "hourglass energy {:.3g} of the internal energy before any erosion (over {:g}): the "
        "one-point elements' hourglass modes carry the deformation; use element_formulation: "
        "selective-reduced{}",
        hourglass_ratio, kHourglassWarning, viscous ? " or hourglass_form: stiffness" : ""));
  }
  if (balance > kEnergyBalanceWarning) {
    warnings.push_back(fmt::format(
        "energy balance error up to {:.3g} of the energies (over {:g}): the run does not "
        "conserve energy; a smaller time_step_safety or a finer mesh may help",
        balance, kEnergyBalanceWarning));
  }
  return warnings;
}

/// How the run went: its end, size, threads, time and estimates.
void add_run_figures(nlohmann::json& summary, const LoadedCase& loaded,
                     const solver::ExplicitSolver& solver, const solver::RunEnd& end,
                     const RunRecord& r, const solver::RunEstimate& estimate, double wall,
                     const char* wait_policy) {
  const solver::Model& m = loaded.run.model;
  summary["setup"] = loaded.setup->name;
  summary["case_file"] = loaded.path;
  summary["material"] = loaded.material_name;
  summary["end"] = end_reason_key(end.reason);
  summary["message"] = end.message;
  summary["time_ms"] = solver.time_ms();
  summary["cycles"] = solver.cycles();
  // A symmetric model's energies, reactions and contact forces are its own; the set-up's
  // figures (force_N, peak_force_N, ...) are the whole specimen's.
  summary["model_fraction"] = solver::model_fraction(m);
  summary["elements"] = m.mesh.element_count();
  summary["nodes"] = m.mesh.node_count();
  summary["threads"] = omp_get_max_threads();
  summary["omp_wait_policy"] = wait_policy != nullptr ? wait_policy : "";
  summary["wall_s"] = wall;
  summary["estimated_cycles"] = finite_or_nan(r.estimated_cycles);
  summary["estimated_wall_s"] = finite_or_nan(r.estimated_wall);
  summary["estimated_memory_bytes"] = estimate.memory_bytes;
  summary["element_cycles_per_s"] =
      wall > 0.0 ? double(m.mesh.element_count()) * double(solver.cycles()) / wall : 0.0;
}

/// The final energies, erosion and where the skin opened, and each block's energies.
void add_energy_figures(nlohmann::json& summary, const solver::ExplicitSolver& solver,
                        const RunRecord& r, int field_frames) {
  const solver::HistoryRow& last = r.last;
  summary["energy_balance_error_final"] = last.energy.balance_error();
  summary["hourglass_to_internal"] = finite_or_nan(r.hourglass_ratio);
  summary["external_work_mJ"] = last.energy.external_work;
  summary["internal_energy_mJ"] = last.energy.internal;
  summary["hourglass_energy_mJ"] = last.energy.hourglass;
  summary["contact_energy_mJ"] = last.energy.contact;
  summary["friction_energy_mJ"] = last.energy.friction;
  summary["eroded_elements"] = last.eroded_elements;
  if (const long e = solver.first_eroded_element(); e >= 0) {
    // Where the skin opened, and the size and stretch it eroded at (a size regularisation
    // makes them the element's own).
    const auto i = static_cast<std::size_t>(e);
    summary["first_eroded_element"] = e + 1;
    summary["first_eroded_element_size_mm"] = std::cbrt(solver.reference_volume_mm3(i));
    summary["first_eroded_element_erosion_stretch"] = solver.erosion_stretch()[i];
  }
  summary["max_damage"] = last.max_damage;
  summary["field_frames"] = field_frames;
  // Subcycling: the element updates done, against every element in every cycle, and the
  // subcycled updates whose interval outgrew the element's stable step (0 expected).
  summary["element_updates"] = solver.element_updates();
  summary["element_updates_every_cycle"] =
      static_cast<long>(solver.model().mesh.element_count()) * (solver.cycles() + 1);
  summary["subcycling_oversteps"] = solver.subcycling_oversteps();
  for (const solver::ExplicitSolver::BlockEnergy& b : solver.block_energies()) {
    summary["energy_by_block_mJ"][b.block] = {{"stress_work", b.stress_work_mJ},
                                              {"hourglass", b.hourglass_mJ}};
  }
  const std::vector<solver::BlockStep> last_steps = solver.block_steps();
  const std::vector<solver::BlockStep>& first = solver.first_block_steps();
  for (std::size_t k = 0; k < last_steps.size(); ++k) {
    const double first_ms = k < first.size() ? first[k].stable_ms : NAN; // none: no cycle ran
    summary["step_by_block_ms"][last_steps[k].block] = {
        {"first_cycle", finite_or_nan(first_ms)},
        {"last_cycle", finite_or_nan(last_steps[k].stable_ms)}};
  }
}

/// The set-up's figures. A run stopped on a numerical failure has none that are valid (a peak
/// force there may be the spike of an inverted element): they are written as null, and what
/// they read before the failure goes under before_failure for diagnosis; an interrupted run's
/// figures are those of a run cut short, kept apart the same way.
void add_setup_figures(nlohmann::json& summary, const setups::SetupRun& run,
                       const solver::RunEnd& end, const RunRecord& r) {
  const bool interrupted = end.reason == solver::RunEnd::Reason::interrupted;
  const bool valid = end.reason != solver::RunEnd::Reason::failed && !interrupted;
  summary["results_valid"] = valid;
  for (const auto& [key, value] : run.summary(r.times, r.probes)) {
    const nlohmann::json figure = is_flag_key(key) && std::isfinite(value)
                                      ? nlohmann::json(value != 0.0)
                                      : nlohmann::json(finite_or_nan(value));
    if (valid) {
      summary[key] = figure;
    } else {
      summary[key] = nullptr;
      summary[interrupted ? "before_interruption" : "before_failure"][key] = figure;
    }
  }
}

/// The field frames' outputs, recorded in the folder when the run writes fields.
void record_field_outputs(io::RunFolder& folder, const solver::Model& model) {
  folder.record("fields.pvd");
  folder.record("fields");
  folder.record("fields.py");
  if (!model.bodies.empty()) {
    folder.record("bodies.pvd");
  }
}

} // namespace

double summary_number(const nlohmann::json& summary, const char* key) {
  if (!summary.contains(key)) {
    return NAN;
  }
  const nlohmann::json& v = summary[key];
  if (v.is_boolean()) {
    return v.get<bool>() ? 1.0 : 0.0;
  }
  return v.is_number() ? v.get<double>() : NAN;
}

bool is_flag_key(const std::string& key) {
  constexpr std::string_view suffix = "_failed";
  return key == "failed" || (key.size() > suffix.size() &&
                             key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0);
}

const char* end_reason_key(solver::RunEnd::Reason reason) {
  switch (reason) {
  case solver::RunEnd::Reason::end_time:
    return "end_time";
  case solver::RunEnd::Reason::first_erosion:
    return "first_erosion";
  case solver::RunEnd::Reason::body_stopped:
    return "impactor_stopped";
  case solver::RunEnd::Reason::body_left:
    return "impactor_left";
  case solver::RunEnd::Reason::interrupted:
    return "interrupted";
  case solver::RunEnd::Reason::failed:
    break;
  }
  return "failed";
}

CaseOutcome run_case(LoadedCase& loaded, const std::filesystem::path& out_dir, int threads,
                     std::ostream& progress, const std::atomic<bool>* stop) {
  static const int all_threads = omp_get_max_threads(); // before any run of this process set it
  io::RunFolder folder(out_dir);
  setups::SetupRun& run = loaded.run;
  // The memory was checked when the case was loaded (load_case, at its mesh_size_mm line).
  const solver::RunEstimate estimate = solver::estimate_run(run.model);
  // Unless told, a model whose cycle is too little work for two threads runs on one.
  const bool small = estimate.seconds_per_cycle(1) < kParallelMinCycleS;
  omp_set_num_threads(threads > 0 ? threads : (small ? 1 : all_threads));
  solver::ExplicitSolver solver(run.model);
  const char* wait_policy = std::getenv("OMP_WAIT_POLICY");
  progress << start_line(loaded, estimate, threads <= 0 && small && all_threads > 1, wait_policy)
           << std::flush;

  HistoryFile history(folder, run.model, run.probe.columns);
  FieldWriter fields(out_dir);
  const double field_interval = loaded.common.field_interval_ms;
  if (field_interval > 0.0) {
    record_field_outputs(folder, run.model);
  }
  double next_field = 0.0;
  RunRecord r;
  const auto start = Clock::now();
  auto next_progress = start + std::chrono::seconds(2);
  const double end_ms = run.model.controls.end_time_ms;
  const ErosionWatch erosion = erosion_watch(run.model);
  const solver::RunEnd end = solver.run(
      [&](const solver::HistoryRow& row) {
        if (row.cycle == 0) {
          r.estimated_cycles = solver::RunEstimate::cycles(end_ms, row.time_step_ms);
          r.estimated_wall = r.estimated_cycles * estimate.seconds_per_cycle(omp_get_max_threads());
          progress << cost_line(loaded.setup->name, end_ms, row.time_step_ms, r.estimated_cycles,
                                r.estimated_wall, omp_get_max_threads())
                   << block_step_line(loaded.setup->name, solver.first_block_steps()) << std::flush;
        }
        const solver::Energy& e = row.energy;
        r.balance.emplace_back(e.balance_error(), e.scale());
        if (row.eroded_elements == 0 && e.internal > 0.0) {
          r.hourglass_ratio = e.hourglass / e.internal;
        }
        std::vector<double> values = run.probe.values(solver, row);
        if (values.size() != run.probe.columns.size()) {
          throw std::logic_error(fmt::format("set-up {}: {} probe values for {} columns",
                                             loaded.setup->name, values.size(),
                                             run.probe.columns.size()));
        }
        history.write(row, values);
        r.times.push_back(row.time_ms);
        r.probes.push_back(std::move(values));
        if (run.profile && row.eroded_elements == 0) {
          r.profile_rows = run.profile->rows(solver);
        }
        r.last = row;
        if (field_interval > 0.0 && row.time_ms >= next_field * (1.0 - 1e-12)) {
          fields.write(solver);
          next_field = row.time_ms + field_interval;
        }
        if (const auto now = Clock::now(); now >= next_progress) {
          progress << progress_line(row, end_ms, std::chrono::duration<double>(now - start).count(),
                                    erosion_progress(erosion, solver,
                                                     run.model.controls.end_at_first_erosion),
                                    r.hourglass_ratio)
                   << std::flush; // a log file is read while it grows
          next_progress = now + std::chrono::seconds(2);
        }
      },
      stop);
  if (field_interval > 0.0 && (fields.frames() == 0 || solver.time_ms() > r.times.back() - 1e-12)) {
    fields.write(solver); // the last state, also when the run stopped early
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  if (run.profile) {
    write_profile(folder, run.profile->name + ".csv", run.profile->columns, r.profile_rows);
  }
  if (run.tables) {
    for (const setups::SeriesTable& t : run.tables(r.times, r.probes)) {
      write_profile(folder, t.name + ".csv", t.columns, t.rows);
    }
  }

  nlohmann::json summary;
  add_run_figures(summary, loaded, solver, end, r, estimate, wall, wait_policy);
  const double balance = worst_balance(r);
  summary["energy_balance_error_max"] = balance;
  const std::vector<std::string> warnings = numerical_warnings(loaded, r.hourglass_ratio, balance);
  summary["numerically_suspect"] = !warnings.empty();
  summary["warnings"] = warnings;
  for (const std::string& w : warnings) {
    progress << fmt::format("{}: WARNING {}\n", loaded.setup->name, w) << std::flush;
  }
  add_energy_figures(summary, solver, r, fields.frames());
  add_setup_figures(summary, run, end, r);
  folder.record("summary.json");
  io::write_file(out_dir / "summary.json", summary.dump(2) + "\n");
  return {end, solver.cycles(), wall, std::move(summary)};
}

} // namespace dermadyn::cases
