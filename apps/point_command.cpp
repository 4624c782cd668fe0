/// dermadyn point — runs one material through a lab loading path at a material point and
/// writes its stress-stretch history as CSV.
///
/// Sample run (dynamic tension of the average skin set at 180 /s, ch. 5 of the source):
///   dermadyn point --material skin-average --path uniaxial --rate-per-s 180
///                  --stretch 1.7 --out tension.csv
///   -> skin-average uniaxial at 180 /s: engineering UTS ... MPa at stretch ...; failure at ...
/// Stress relaxation as in the source's experiments (about 2 /s to 10-30 % strain, 60 s holds):
///   dermadyn point --path relaxation --rate-per-s 2 --stretch 1.1,1.15,1.2,1.3
///                  --hold-ms 60000 --out relaxation.csv

#include "apps/commands.hpp"
#include "io/material_file.hpp"
#include "io/point_csv.hpp"
#include "point/driver.hpp"

#include <fmt/format.h>
#include <memory>

namespace dermadyn::apps {
namespace {

struct PointArgs {
  std::string material = "skin-average";
  std::string path = "uniaxial";
  double rate_per_s = 180.0;
  std::vector<double> stretches;
  std::optional<double> hold_ms;
  std::optional<double> poisson;
  int steps = 1000;
  int cycles = 1;
  std::string direction = "in-plane";
  std::string out;
};

/// Levels used when --stretch is not given: past failure for tension, the source's
/// relaxation levels (10, 15, 20, 30 % strain), one pristine cycle for load-unload.
std::vector<double> default_stretches(point::PathKind kind) {
  switch (kind) {
  case point::PathKind::relaxation:
    return {1.1, 1.15, 1.2, 1.3};
  case point::PathKind::load_unload:
    return {1.3};
  default:
    return {1.7};
  }
}

int run_point(const PointArgs& a) {
  material::Material m = io::resolve_material(a.material);
  if (a.poisson) {
    m = material::with_poisson_ratio(m, *a.poisson);
  }
  point::PathOptions options;
  options.kind = point::parse_path(a.path);
  options.rate_per_s = a.rate_per_s;
  options.stretches = a.stretches.empty() ? default_stretches(options.kind) : a.stretches;
  options.hold_ms = a.hold_ms.value_or(options.kind == point::PathKind::relaxation ? 60000.0 : 0.0);
  options.steps = a.steps;
  options.cycles = a.cycles;
  options.direction = point::parse_direction(a.direction);
  point::validate(options);

  const point::PointRun run = point::run(m, options);
  io::write_point_csv(a.out, run.rows); // written even when the run stopped early
  if (point::is_tension(options.kind) || options.kind == point::PathKind::load_unload) {
    fmt::print("{}\n", point::summary_line(m, options, run));
  }
  fmt::print("wrote {} rows to {}\n", run.rows.size(), a.out);
  if (const std::string warning = point::stability_warning(m, run); !warning.empty()) {
    fmt::print(stderr, "dermadyn: {}\n", warning);
  }
  if (!run.error.empty()) {
    fmt::print(stderr, "dermadyn: error: {}: the path stopped at {}\n", material::name(m),
               run.error);
    return 1;
  }
  return 0;
}

} // namespace

void add_point_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<PointArgs>();
  CLI::App* cmd = app.add_subcommand(
      "point", "Drive a material point through a loading path and write time_ms,stretch,... CSV");
  cmd->add_option("--material", args->material,
                  "built-in set (skin-average, skin-upper, skin-lower, ...-c, ...-ti) or FILE.yaml")
      ->capture_default_str();
  cmd->add_option("--path", args->path,
                  "uniaxial | uniaxial-strain | equibiaxial | relaxation | load-unload")
      ->capture_default_str();
  cmd->add_option("--rate-per-s", args->rate_per_s, "engineering strain rate, 1/s")
      ->capture_default_str();
  cmd->add_option("--stretch", args->stretches,
                  "target stretch; a comma list of levels for relaxation and load-unload "
                  "(default 1.7; relaxation 1.1,1.15,1.2,1.3; load-unload 1.3)")
      ->delimiter(',');
  cmd->add_option("--hold-ms", args->hold_ms,
                  "hold after each level (relaxation, default 60000) or cycle, ms");
  cmd->add_option("--poisson", args->poisson, "override the law's Poisson ratio");
  cmd->add_option("--steps", args->steps, "increments per ramp and per hold")
      ->capture_default_str();
  cmd->add_option("--cycles", args->cycles, "repeats of the level list (load-unload)")
      ->capture_default_str();
  cmd->add_option("--direction", args->direction,
                  "in-plane | through-thickness: loading axis against the skin's normal (a "
                  "transversely isotropic set, ...-ti; the others respond alike)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "output CSV file")->required();
  cmd->callback([args, &action] { action = [args] { return run_point(*args); }; });
}

} // namespace dermadyn::apps
