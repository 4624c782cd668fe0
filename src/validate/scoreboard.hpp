#pragma once
/// @file scoreboard.hpp
/// The validation scoreboard: one row per (material, experiment, quantity) with the
/// experiment's figure, the source's own model figure where published, dermadyn's figure and a
/// verdict; written as Markdown (scoreboard.md) and JSON (scoreboard.json).

#include <filesystem>
#include <string>
#include <vector>

namespace dermadyn::validate {

/// How a row compares with its reference.
enum class Verdict {
  inside,     ///< within the experiment's 1-SD band (or tolerance band)
  outside,    ///< outside it
  reported,   ///< no band to compare with: the figure is reported only
  run_failed, ///< the run behind the row stopped on an error; no figure
};
[[nodiscard]] const char* verdict_key(Verdict v);

struct Row {
  std::string material;               ///< skin set or file; "-" for a study row
  std::string experiment;             ///< e.g. "dynamic tension 180 /s, parallel"
  std::string quantity;               ///< with its unit, e.g. "UTS_MPa"
  double experiment_mean = 0.0 / 0.0; ///< NaN: none
  double experiment_sd = 0.0 / 0.0;   ///< half-width of the band; NaN: none
  std::string experiment_text;        ///< how the reference reads, e.g. "25.5 +- 5.4 (n = 6)"
  std::string source_model = "-";     ///< the source's model figure, "-" where unpublished
  double value = 0.0 / 0.0;           ///< dermadyn's figure
  Verdict verdict = Verdict::reported;
  std::string note; ///< distance, ratio or the failure message
};

/// A row against a mean +- sd band: verdict inside/outside and the distance in SDs in `note`.
[[nodiscard]] Row banded(Row row);

struct Scoreboard {
  std::string date_utc;
  std::string version;
  bool quick = false;
  std::vector<std::string> materials;
  std::vector<std::string> labels; ///< each material's name in the rows and its folder
  std::string muscle;              ///< the sub-system's muscle
  std::vector<Row> rows;
  double wall_s = 0.0;
};

/// Writes DIR/scoreboard.md and DIR/scoreboard.json; throws std::runtime_error naming the file
/// that cannot be written.
void write_scoreboard(const std::filesystem::path& dir, const Scoreboard& board);

} // namespace dermadyn::validate
