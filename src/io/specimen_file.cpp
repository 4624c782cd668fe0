#include "io/specimen_file.hpp"

#include "io/input_error.hpp"
#include "io/table_checks.hpp"
#include "io/table_csv.hpp"
#include "io/yaml_reader.hpp"

#include <array>
#include <filesystem>
#include <fmt/format.h>
#include <string_view>

namespace dermadyn::io {
namespace {

/// A unit a record may be declared in and its factor to the program's (ms, N, mm).
struct Unit {
  std::string_view name;
  double factor;
};
constexpr std::array<Unit, 2> kTimeUnits{{{"ms", 1.0}, {"s", 1000.0}}};
constexpr std::array<Unit, 3> kForceUnits{{{"N", 1.0}, {"kN", 1000.0}, {"lbf", 4.4482216152605}}};
constexpr std::array<Unit, 3> kLengthUnits{{{"mm", 1.0}, {"m", 1000.0}, {"in", 25.4}}};

template <std::size_t N>
double factor(const YamlMap& root, std::string_view key, const std::array<Unit, N>& units) {
  if (!root.has(key)) {
    return 1.0; // the program's own unit
  }
  const std::string text = root.text(key);
  std::vector<std::string_view> names;
  for (const Unit& u : units) {
    if (u.name == text) {
      return u.factor;
    }
    names.push_back(u.name);
  }
  root.fail(key, fmt::format("one of {}", fmt::join(names, ", ")), "'" + text + "'");
}

double positive(const YamlMap& root, std::string_view key) {
  const double v = root.number(key);
  if (!(v > 0.0)) {
    root.fail(key, "a positive number (mm)", fmt::format("{}", v));
  }
  return v;
}

/// The SD `key` of a measurement of `value` mm: 0 or more and below the value; 0 where absent
/// (nothing declared, nothing propagated).
double measurement_sd(const YamlMap& root, std::string_view key, double value) {
  if (!root.has(key)) {
    return 0.0;
  }
  const double v = root.number(key);
  if (!(v >= 0.0 && v < value)) {
    root.fail(key,
              fmt::format("a standard deviation from 0 to below the measurement, {} mm", value),
              fmt::format("{}", v));
  }
  return v;
}

data::ReduceFilter filter_of(const YamlMap& root) {
  data::ReduceFilter f;
  const std::string name = root.has("filter") ? root.text("filter") : "none";
  if (name == "butterworth") {
    f.kind = data::ReduceFilter::Kind::butterworth;
    const double order = root.number("filter_order");
    if (!(order >= 2 && order <= 20) || order != std::floor(order) || int(order) % 2 != 0) {
      root.fail("filter_order", "an even number of poles from 2 to 20", fmt::format("{}", order));
    }
    f.order = int(order);
    f.cutoff_hz = root.number("filter_cutoff_hz");
    if (!(f.cutoff_hz > 0.0)) {
      root.fail("filter_cutoff_hz", "a positive frequency (Hz)", fmt::format("{}", f.cutoff_hz));
    }
  } else if (name == "cfc60" || name == "cfc180" || name == "cfc600" || name == "cfc1000") {
    f.kind = data::ReduceFilter::Kind::cfc;
    f.cfc_class = std::stoi(name.substr(3));
  } else if (name != "none") {
    root.fail("filter", "none, cfc60, cfc180, cfc600, cfc1000 or butterworth", "'" + name + "'");
  }
  return f;
}

} // namespace

Specimen read_specimen(const std::string& path) {
  const YamlFile file(path);
  const YamlMap root = file.root();
  root.allow_only({"specimen",        "orientation",        "width_mm",
                   "thickness_mm",    "gauge_length_mm",    "width_sd_mm",
                   "thickness_sd_mm", "gauge_length_sd_mm", "record",
                   "time_column",     "force_column",       "displacement_column",
                   "marker_a_column", "marker_b_column",    "time_unit",
                   "force_unit",      "length_unit",        "filter",
                   "filter_order",    "filter_cutoff_hz",   "max_dropout_samples"});
  Specimen s;
  s.path = path;
  s.name = root.text("specimen");
  if (s.name.find_first_not_of(
          "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-") !=
          std::string::npos ||
      s.name.front() == '.') {
    root.fail("specimen", "a name of letters, digits, '.', '_' and '-' (it names the curve's file)",
              "'" + s.name + "'");
  }
  s.orientation = root.has("orientation") ? root.text("orientation") : "unknown";
  if (s.orientation != "parallel" && s.orientation != "perpendicular" &&
      s.orientation != "unknown") {
    root.fail("orientation", "parallel, perpendicular or unknown (to Langer's lines)",
              "'" + s.orientation + "'");
  }
  s.geometry.width_mm = positive(root, "width_mm");
  s.geometry.thickness_mm = positive(root, "thickness_mm");
  s.geometry.width_sd_mm = measurement_sd(root, "width_sd_mm", s.geometry.width_mm);
  s.geometry.thickness_sd_mm = measurement_sd(root, "thickness_sd_mm", s.geometry.thickness_mm);
  const bool crosshead = root.has("displacement_column");
  const bool markers = root.has("marker_a_column") || root.has("marker_b_column");
  if (crosshead == markers) {
    root.fail(crosshead ? "marker_a_column" : "displacement_column",
              "either displacement_column (the crosshead's travel) or marker_a_column and "
              "marker_b_column (two tracked gauge markers)",
              crosshead ? "both" : "neither");
  }
  if (crosshead) {
    s.geometry.gauge_length_mm = positive(root, "gauge_length_mm");
    s.geometry.gauge_length_sd_mm =
        measurement_sd(root, "gauge_length_sd_mm", s.geometry.gauge_length_mm);
    s.length_columns = {root.text("displacement_column")};
  } else {
    if (root.has("gauge_length_sd_mm")) {
      root.fail("gauge_length_sd_mm",
                "no gauge length SD with gauge markers (the reduction takes the gauge length and "
                "its standard error from the markers' record)",
                "a declared SD");
    }
    s.length_columns = {root.text("marker_a_column"), root.text("marker_b_column")};
  }
  s.record_path =
      (std::filesystem::path(path).parent_path() / root.text("record")).lexically_normal().string();
  s.time_column = root.text("time_column");
  s.force_column = root.text("force_column");
  s.time_factor = factor(root, "time_unit", kTimeUnits);
  s.force_factor = factor(root, "force_unit", kForceUnits);
  s.length_factor = factor(root, "length_unit", kLengthUnits);
  s.options.filter = filter_of(root);
  if (root.has("max_dropout_samples")) {
    const double m = root.number("max_dropout_samples");
    if (!(m >= 0 && m <= 1e6) || m != std::floor(m)) {
      root.fail("max_dropout_samples", "a whole number of samples from 0 to 1e6",
                fmt::format("{}", m));
    }
    s.options.max_dropout_samples = std::size_t(m);
  }
  return s;
}

namespace {

/// The record's table (its lines, for messages) and the record it holds.
std::pair<Table, data::RawRecord> read_raw(const Specimen& s) {
  TableRules rules{{s.time_column, s.force_column}, s.time_column, 3, true};
  rules.required.insert(rules.required.end(), s.length_columns.begin(), s.length_columns.end());
  if (!s.crosshead()) {
    rules.may_be_missing = s.length_columns;
  }
  Table t = read_table(s.record_path, rules);
  if (s.options.filter.kind != data::ReduceFilter::Kind::none) {
    (void)uniform_step(t, s.time_column); // a filter needs one sample rate
  }
  const auto scaled = [&t](const std::string& name, double f) {
    std::vector<double> v = t.column(name);
    for (double& x : v) {
      x *= f;
    }
    return v;
  };
  data::RawRecord r;
  r.time_ms = scaled(s.time_column, s.time_factor);
  r.force_N = scaled(s.force_column, s.force_factor);
  if (s.crosshead()) {
    r.displacement_mm = scaled(s.length_columns[0], s.length_factor);
  } else {
    r.marker_a_mm = scaled(s.length_columns[0], s.length_factor);
    r.marker_b_mm = scaled(s.length_columns[1], s.length_factor);
  }
  return {std::move(t), std::move(r)};
}

} // namespace

data::RawRecord read_record(const Specimen& s) {
  return read_raw(s).second;
}

data::ReducedCurve reduce_specimen(const Specimen& s) {
  auto [table, record] = read_raw(s);
  try {
    return data::reduce(std::move(record), s.geometry, s.options);
  } catch (const data::RecordError& e) {
    throw InputError(s.record_path, row_line(table, e.row), "record", "a usable record", e.what());
  }
}

} // namespace dermadyn::io
