/// dermadyn run — runs a case file (written by `dermadyn new`) and writes DIR/history.csv,
/// DIR/summary.json and DIR/fields.pvd with DIR/fields/*.vtu for ParaView.
///
///   dermadyn new single-element > se.yaml
///   dermadyn run se.yaml --out se --threads 2
///   -> single-element: first_erosion at t = 3.39 ms after 2400 cycles ...

#include "apps/commands.hpp"
#include "io/case_runner.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <iostream>
#include <memory>

namespace dermadyn::apps {
namespace {

struct RunArgs {
  std::string case_file;
  std::string out;
  int threads = 0;
};

int run_run(const RunArgs& a) {
  io::LoadedCase loaded = io::load_case(a.case_file);
  const std::string out =
      a.out.empty() ? std::filesystem::path(a.case_file).replace_extension("").string() : a.out;
  const io::CaseOutcome o = io::run_case(loaded, out, a.threads, std::cerr);
  std::string how = o.end.reason == solver::RunEnd::Reason::failed
                        ? std::string("FAILED")
                        : std::string(io::end_reason_key(o.end.reason));
  std::replace(how.begin(), how.end(), '_', ' '); // "first erosion", "impactor stopped"

  fmt::print("{}: {} after {} cycles in {:.2f} s; wrote {}/history.csv, summary.json, "
             "fields.pvd\n",
             loaded.setup->name, how, o.cycles, o.wall_s, out);
  if (o.end.reason == solver::RunEnd::Reason::failed) {
    fmt::print(stderr, "dermadyn: error: {} (outputs so far kept in {})\n", o.end.message, out);
    return 1;
  }
  return 0;
}

} // namespace

void add_run_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a case file");
  cmd->add_option("case", args->case_file, "case file (.yaml)")->required();
  cmd->add_option("--out", args->out, "output folder (default: the case file's name)");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  cmd->callback([args, &action] { action = [args] { return run_run(*args); }; });
}

} // namespace dermadyn::apps
