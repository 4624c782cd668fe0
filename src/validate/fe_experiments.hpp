#pragma once
/// @file fe_experiments.hpp
/// The finite-element experiments of the scoreboard, each run as a case of its set-up in its
/// own folder: the dynamic indentation (three variants) against the 1-SD box, the sub-system
/// tube test against its ~500 N, and the two 40 g cylinder validation impacts with the
/// source's model-size check (a model of twice the radius).

#include "validate/scoreboard.hpp"

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace dermadyn::validate {

using Overrides = std::vector<std::pair<std::string, std::string>>;

/// What one FE run gave: its summary.json, or why it stopped.
struct RunResult {
  bool ok = false; ///< ran to a regular end (not a numerical failure, not an error)
  std::string message;
  nlohmann::json summary;
};

/// Writes DIR/case.yaml for `setup` with `overrides` (the case file `dermadyn new` writes),
/// runs it into DIR on `threads` threads (progress in DIR/run.log) and reads the summary.
/// Never throws: a bad case or a failed run comes back with ok = false and the message.
[[nodiscard]] RunResult run_setup(const std::string& setup, const Overrides& overrides,
                                  const std::filesystem::path& dir, int threads);

/// One scoreboard task: returns its rows. Tasks are independent and may run at once.
using Task = std::function<std::vector<Row>()>;

struct FeOptions {
  std::string material; ///< a set name or an absolute material-file path
  std::string label;    ///< the material as the scoreboard names it
  std::string muscle;   ///< the sub-system's muscle: a set name or an absolute file path
  std::filesystem::path dir;
  bool quick = false; ///< coarse meshes
  int threads = 1;    ///< per run
};

/// The tasks of every FE experiment for one material.
[[nodiscard]] std::vector<Task> fe_tasks(const FeOptions& o);

} // namespace dermadyn::validate
