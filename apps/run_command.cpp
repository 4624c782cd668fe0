/// dermadyn run — runs a case file (written by `dermadyn new`) and writes DIR/history.csv,
/// DIR/summary.json and DIR/fields.pvd with DIR/fields/*.vtu for ParaView.
///
///   dermadyn new single-element > se.yaml
///   dermadyn run se.yaml --out se --threads 2
///   -> single-element: first_erosion at t = 3.39 ms after 2400 cycles ...

#include "apps/commands.hpp"
#include "cases/case_runner.hpp"
#include "cases/deck_case.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <fmt/format.h>
#include <iostream>
#include <memory>

namespace dermadyn::apps {
namespace {

struct RunArgs {
  std::string case_file;
  std::string out;
  std::string units;
  int threads = 0;
};

/// A case file, or a keyword deck in the declared units (required: no silent default).
cases::LoadedCase load(const RunArgs& a) {
  if (!cases::is_keyword_deck(a.case_file)) {
    if (!a.units.empty()) {
      throw io::InputError(a.case_file, 0, "--units", "a keyword deck (.k) to go with it",
                           "a case file");
    }
    return cases::load_case(a.case_file);
  }
  if (a.units.empty()) {
    throw io::InputError(a.case_file, 0, "--units",
                         "the deck's unit system: " + io::deck_unit_names(), "none given");
  }
  return cases::load_deck_case(a.case_file, io::deck_units(a.units));
}

/// Set by the first SIGINT or SIGTERM: the run ends after the cycle it is in, with its summary
/// and tables written. The handler is then the default again, so a second signal ends the
/// process at once.
std::atomic<bool> stop_requested{false};
std::atomic<int> stop_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "set from a signal handler");

extern "C" void on_stop_signal(int signal) {
  stop_signal.store(signal, std::memory_order_relaxed);
  stop_requested.store(true, std::memory_order_relaxed);
}

void catch_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  action.sa_flags = SA_RESETHAND; // the second signal takes the default action: exit now
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int run_run(const RunArgs& a) {
  cases::LoadedCase loaded = load(a);
  const std::string out =
      a.out.empty() ? std::filesystem::path(a.case_file).replace_extension("").string() : a.out;
  catch_stop_signals();
  const cases::CaseOutcome o = cases::run_case(loaded, out, a.threads, std::cerr, &stop_requested);
  std::string how = o.end.reason == solver::RunEnd::Reason::failed
                        ? std::string("FAILED")
                        : std::string(cases::end_reason_key(o.end.reason));
  std::replace(how.begin(), how.end(), '_', ' '); // "first erosion", "impactor stopped"

  const int frames = o.summary.value("field_frames", 0);
  const double updates = o.summary.value("element_updates", 0.0);
  const double every = o.summary.value("element_updates_every_cycle", 0.0);
  const std::string subcycled =
      every > 0.0 && updates < every
          ? fmt::format(" (subcycled: {:.0f} % of the elements updated a cycle)",
                        100.0 * updates / every)
          : std::string();
  fmt::print("{}: {} after {} cycles{} in {:.2f} s; wrote {}/history.csv, summary.json{}\n",
             loaded.setup->name, how, o.cycles, subcycled, o.wall_s, out,
             frames > 0 ? fmt::format(", fields.pvd ({} frames)", frames) : std::string());
  if (o.end.reason == solver::RunEnd::Reason::failed) {
    fmt::print(stderr, "dermadyn: error: {} (outputs so far kept in {})\n", o.end.message, out);
    return 1;
  }
  if (o.end.reason == solver::RunEnd::Reason::interrupted) {
    fmt::print(stderr, "dermadyn: {} by signal {} (outputs so far kept in {})\n", o.end.message,
               stop_signal.load(), out);
    return 128 + stop_signal.load(); // as a shell reports a process the signal ended
  }
  return 0;
}

} // namespace

void add_run_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a case file");
  cmd->add_option("case", args->case_file, "case file (.yaml) or LS-DYNA keyword deck (.k)")
      ->required();
  cmd->add_option("--units", args->units, "a keyword deck's unit system: " + io::deck_unit_names());
  cmd->add_option("--out", args->out, "output folder (default: the case file's name)");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  cmd->callback([args, &action] { action = [args] { return run_run(*args); }; });
}

} // namespace dermadyn::apps
