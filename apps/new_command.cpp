/// dermadyn new — prints a complete case file for a named set-up, every key written out with
/// its unit, meaning and valid range; key=value arguments replace defaults (checked).
///
///   dermadyn new single-element material=skin-upper > se.yaml
///   dermadyn new dogbone mesh_size_mm=0.5 rate_per_s=75 > db.yaml
///   dermadyn new study configurations=all mode=matrix > study.yaml
///   dermadyn new --list

#include "apps/commands.hpp"
#include "cases/case_file.hpp"
#include "study/study_file.hpp"

#include <fmt/format.h>
#include <memory>

namespace dermadyn::apps {
namespace {

struct NewArgs {
  std::string setup;
  std::vector<std::string> assignments;
  bool list = false;
};

int run_new(const NewArgs& a) {
  if (a.list || a.setup.empty()) {
    for (const setups::Setup& s : setups::setups()) {
      fmt::print("{:<16} {}\n", s.name, s.description);
    }
    fmt::print("{:<16} {}\n", "study",
               "impact study: configurations x masses x velocities (dermadyn study)");
    return a.list ? 0 : 2;
  }
  std::vector<std::pair<std::string, std::string>> overrides;
  for (const std::string& kv : a.assignments) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw io::InputError("command line", 0, "", "key=value", "'" + kv + "'");
    }
    // A line break or '#' in the text would write a key (or hide a value) of its own.
    if (kv.find_first_of("\r\n#") != std::string::npos) {
      throw io::InputError("command line", 0, kv.substr(0, eq), "a value on one line without '#'",
                           fmt::format("'{}'", kv.substr(eq + 1, 60)));
    }
    overrides.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  if (a.setup == "study") {
    fmt::print("{}", study::study_yaml(overrides));
    return 0;
  }
  const setups::Setup* setup = nullptr;
  try {
    setup = &setups::find_setup(a.setup);
  } catch (const std::invalid_argument&) {
    std::vector<std::string_view> names;
    for (const setups::Setup& s : setups::setups()) {
      names.push_back(s.name);
    }
    throw io::InputError("command line", 0, "SETUP",
                         fmt::format("a set-up: one of {}", fmt::join(names, ", ")),
                         "'" + a.setup + "'");
  }
  fmt::print("{}", cases::case_yaml(*setup, overrides));
  return 0;
}

} // namespace

void add_new_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<NewArgs>();
  CLI::App* cmd = app.add_subcommand("new", "Print a complete case file for a set-up");
  cmd->add_option("setup", args->setup, "set-up name (single-element, dogbone)");
  cmd->add_option("assignments", args->assignments, "key=value replacing a default");
  cmd->add_flag("--list", args->list, "list the set-ups");
  cmd->callback([args, &action] { action = [args] { return run_new(*args); }; });
}

} // namespace dermadyn::apps
