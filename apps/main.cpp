/// dermadyn — explicit finite-element prediction of open skin injury from ballistic blunt
/// impact. This file wires the subcommands; each lives in its own file.
///
///   dermadyn point --material skin-average --path uniaxial --rate-per-s 180 --out t.csv
///   dermadyn material list

#include "apps/commands.hpp"
#include "io/input_error.hpp"
#include "material/parameter.hpp"

#include <cstdio>
#include <fmt/format.h>

int main(int argc, char** argv) {
  CLI::App app{"dermadyn: QLV-Ogden skin damage and blunt-impact laceration prediction"};
  app.set_version_flag("--version", "dermadyn 0.1.0");
  app.require_subcommand(1);
  dermadyn::apps::Action action;
  dermadyn::apps::add_point_command(app, action);
  dermadyn::apps::add_material_command(app, action);
  dermadyn::apps::add_new_command(app, action);
  dermadyn::apps::add_run_command(app, action);
  dermadyn::apps::add_data_command(app, action);
  dermadyn::apps::add_fit_command(app, action);
  dermadyn::apps::add_study_command(app, action);
  dermadyn::apps::add_validate_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return action();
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
