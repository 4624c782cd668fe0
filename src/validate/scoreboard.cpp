#include "validate/scoreboard.hpp"

#include "io/output_file.hpp"

#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace dermadyn::validate {
namespace {

std::string number(double v) {
  return std::isfinite(v) ? fmt::format("{:.4g}", v) : "-";
}

nlohmann::json json_number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

/// A Markdown table cell: pipes escaped, line breaks flattened.
std::string cell(std::string text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') {
      out += "\\|";
    } else {
      out += (c == '\n') ? ' ' : c;
    }
  }
  return out.empty() ? "-" : out;
}

std::string markdown(const Scoreboard& b) {
  std::string md = "# dermadyn validation scoreboard\n\n";
  md += fmt::format("{} · {} · {} · materials: {} · muscle: {} · {:.1f} s\n\n", b.date_utc,
                    b.version, b.quick ? "quick (coarse meshes)" : "full",
                    fmt::join(b.materials, ", "), b.muscle, b.wall_s);
  md += "Experiments of the source dissertation (reference data); the dynamic indentation and the "
        "literature thresholds are validation only: no parameter is fitted to them.\n\n";
  int inside = 0;
  int banded_rows = 0;
  int failed = 0;
  for (const Row& r : b.rows) {
    banded_rows += (r.verdict == Verdict::inside || r.verdict == Verdict::outside) ? 1 : 0;
    inside += r.verdict == Verdict::inside ? 1 : 0;
    failed += r.verdict == Verdict::run_failed ? 1 : 0;
  }
  md += fmt::format("**{} of {} banded rows inside their band; {} rows whose run failed.**\n\n",
                    inside, banded_rows, failed);
  md += "| material | experiment | quantity | experiment | source's model | dermadyn | verdict | "
        "note |\n|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : b.rows) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", cell(r.material),
                      cell(r.experiment), cell(r.quantity), cell(r.experiment_text),
                      cell(r.source_model), number(r.value), verdict_key(r.verdict), cell(r.note));
  }
  return md;
}

nlohmann::json json(const Scoreboard& b) {
  nlohmann::json j;
  j["date_utc"] = b.date_utc;
  j["version"] = b.version;
  j["quick"] = b.quick;
  j["materials"] = b.materials;
  j["labels"] = b.labels;
  j["muscle"] = b.muscle;
  j["wall_s"] = b.wall_s;
  j["rows"] = nlohmann::json::array();
  for (const Row& r : b.rows) {
    j["rows"].push_back({{"material", r.material},
                         {"experiment", r.experiment},
                         {"quantity", r.quantity},
                         {"experiment_mean", json_number(r.experiment_mean)},
                         {"experiment_sd", json_number(r.experiment_sd)},
                         {"experiment_text", r.experiment_text},
                         {"source_model", r.source_model},
                         {"value", json_number(r.value)},
                         {"verdict", verdict_key(r.verdict)},
                         {"note", r.note}});
  }
  return j;
}

} // namespace

const char* verdict_key(Verdict v) {
  switch (v) {
  case Verdict::inside:
    return "inside";
  case Verdict::outside:
    return "outside";
  case Verdict::reported:
    return "reported";
  case Verdict::run_failed:
    break;
  }
  return "run failed";
}

Row banded(Row row) {
  if (row.verdict == Verdict::run_failed) {
    return row;
  }
  if (!std::isfinite(row.value)) {
    row.verdict = Verdict::run_failed;
    row.note = row.note.empty() ? "no figure" : row.note;
    return row;
  }
  const double z = (row.value - row.experiment_mean) / row.experiment_sd;
  row.verdict = std::abs(z) <= 1.0 ? Verdict::inside : Verdict::outside;
  const std::string distance = fmt::format("{:+.2f} SD", z);
  row.note = row.note.empty() ? distance : distance + "; " + row.note;
  return row;
}

void write_scoreboard(const std::filesystem::path& dir, const Scoreboard& board) {
  std::filesystem::create_directories(dir);
  io::write_file(dir / "scoreboard.md", markdown(board));
  io::write_file(dir / "scoreboard.json", json(board).dump(2) + "\n");
}

} // namespace dermadyn::validate
