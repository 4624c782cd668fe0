/// dermadyn — explicit finite-element prediction of open skin injury from ballistic blunt
/// impact. This file wires the subcommands; each lives in its own file.
///
///   dermadyn point --material skin-average --path uniaxial --rate-per-s 180 --out t.csv
///   dermadyn material list

#include "apps/commands.hpp"
#include "io/input_error.hpp"
#include "material/parameter.hpp"
#include "mesh/size_limit.hpp"

#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <unistd.h>

namespace {

/// OpenMP's threads spin while they wait for work unless OMP_WAIT_POLICY says "passive", and
/// the runtime reads it once, when it loads, before main. On a machine shared with other work
/// spinning made small runs 10-80x slower on 2 threads than on 1 (issue 29), so unless the user
/// chose a policy, dermadyn starts itself again with the passive one (the same process: exec
/// keeps its id, its arguments and its open files). If that fails it goes on as it is.
void wait_passively(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) {
    return;
  }
  if (setenv("OMP_WAIT_POLICY", "passive", 1) == 0) {
    execv("/proc/self/exe", argv);
  }
}

} // namespace

int main(int argc, char** argv) {
  wait_passively(argv);
  // A study, a validation or a fit builds model after model: their arrays are reused, not
  // faulted in again from the kernel (0.17 s a two-cycle case in page faults, 0.035 s without).
  static_cast<void>(dermadyn::mesh::keep_freed_memory()); // false: only slower
  CLI::App app{"dermadyn: QLV-Ogden skin damage and blunt-impact laceration prediction"};
  app.set_version_flag("--version", "dermadyn 0.1.0");
  app.require_subcommand(1);
  // Any subcommand takes it (`dermadyn run big.yaml --allow-large`): CLI11 hands options a
  // subcommand does not know to the app.
  app.fallthrough();
  bool allow_large = false;
  app.add_flag("--allow-large", allow_large,
               "build models over the memory limit (refused by default, with the estimate)");
  double memory_limit_gib = 0.0;
  app.add_option("--memory-limit-gib", memory_limit_gib,
                 "the memory a model may need, GiB (default: 3/4 of this machine's)")
      ->check(CLI::PositiveNumber);
  dermadyn::apps::Action action;
  dermadyn::apps::add_point_command(app, action);
  dermadyn::apps::add_material_command(app, action);
  dermadyn::apps::add_new_command(app, action);
  dermadyn::apps::add_run_command(app, action);
  dermadyn::apps::add_export_command(app, action);
  dermadyn::apps::add_import_command(app, action);
  dermadyn::apps::add_data_command(app, action);
  dermadyn::apps::add_fit_command(app, action);
  dermadyn::apps::add_study_command(app, action);
  dermadyn::apps::add_validate_command(app, action);
  dermadyn::apps::add_risk_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message; a bad command line is bad input like any other (exit 2), and
    // --help and --version end well (0).
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (memory_limit_gib > 0.0) {
    dermadyn::mesh::set_memory_limit_bytes(memory_limit_gib * dermadyn::mesh::kGiB);
  }
  if (allow_large) {
    dermadyn::mesh::set_memory_limit_bytes(0.0);
  }
  try {
    const int status = action();
    // `new > file` on a full disk: what reached standard output is checked like any file.
    if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
      fmt::print(stderr, "dermadyn: error: standard output: cannot write\n");
      return 1;
    }
    return status;
  } catch (const dermadyn::io::InputError& e) {
    fmt::print(stderr, "dermadyn: error: {}\n", e.what());
  } catch (const dermadyn::material::InvalidParameter& e) {
    fmt::print(stderr, "dermadyn: error: {}\n", e.what());
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "dermadyn: error: {}\n", e.what());
  } catch (const std::exception& e) {
    fmt::print(stderr, "dermadyn: error: {}\n", e.what());
    return 1;
  }
  return 2;
}
