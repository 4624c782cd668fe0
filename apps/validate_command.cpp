/// dermadyn validate — every validation experiment of the reference data for each skin
/// material, one scoreboard: dynamic tension (table 4), stress relaxation, dynamic indentation
/// (three variants, 1-SD box), the sub-system tube test and the two 40 g cylinder impacts with
/// the model-size check, and optionally a finished study's thresholds against the literature.
/// Writes DIR/scoreboard.md, DIR/scoreboard.json, the runs' folders and DIR/*.png.
///
///   dermadyn validate --quick --out val
///   dermadyn validate --material skin-average --material my-skin.yaml --study six --out val

#include "apps/commands.hpp"
#include "apps/plot_script.hpp"
#include "validate/validate.hpp"

#include <algorithm>
#include <cstdio>
#include <fmt/format.h>
#include <iostream>
#include <memory>

namespace dermadyn::apps {
namespace {

struct ValidateArgs {
  validate::ValidateOptions options;
  std::string out;
  std::string study;
  bool no_plots = false;
  std::string python = "/usr/bin/python3";
};

int run_validate(ValidateArgs a) {
  a.options.out = a.out;
  a.options.study_dir = a.study;
  const validate::Scoreboard b = validate::run_validation(a.options, std::cerr);
  const auto failed = std::count_if(b.rows.begin(), b.rows.end(), [](const validate::Row& r) {
    return r.verdict == validate::Verdict::run_failed;
  });
  const auto inside = std::count_if(b.rows.begin(), b.rows.end(), [](const validate::Row& r) {
    return r.verdict == validate::Verdict::inside;
  });
  fmt::print("validate: {} rows ({} inside their band, {} failed) in {:.1f} s; wrote {}/"
             "scoreboard.md and scoreboard.json\n",
             b.rows.size(), inside, failed, b.wall_s, a.out);
  int status = failed > 0 ? 1 : 0;
  if (!a.no_plots && !run_plot_script(a.python, "plot_validation.py", {a.out},
                                      "scoreboard.md and scoreboard.json")) {
    status = 1;
  }
  if (failed > 0) {
    fmt::print(stderr,
               "dermadyn: error: {} scoreboard rows have no figure: their run failed "
               "(see the note column)\n",
               failed);
  }
  return status;
}

} // namespace

void add_validate_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* c = app.add_subcommand(
      "validate", "Run every validation experiment and write the scoreboard (the judge of every "
                  "model change)");
  c->add_option("--material", a->options.materials,
                "skin set or material file, repeatable (default: skin-average, skin-upper, "
                "skin-lower; --quick: the first only)");
  c->add_option("--muscle", a->options.muscle,
                "the sub-system's muscle (ogden-prony set or file), to judge a muscle change")
      ->capture_default_str();
  c->add_flag("--quick", a->options.quick, "coarse meshes and one material (a smoke test)");
  c->add_option("--study", a->study, "a finished study folder: its thresholds vs the literature")
      ->check(CLI::ExistingDirectory);
  c->add_option("--out", a->out, "output folder")->required();
  c->add_option("--jobs", a->options.jobs, "experiments run at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  c->add_option("--threads", a->options.threads, "OpenMP threads per FE run")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  c->add_flag("--no-plots", a->no_plots, "write the tables only");
  c->add_option("--python", a->python, "Python with matplotlib (Debian's)")->capture_default_str();
  c->callback([a, &action] { action = [a] { return run_validate(*a); }; });
}

} // namespace dermadyn::apps
