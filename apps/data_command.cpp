/// dermadyn data — the test-data toolkit: tension metrics, arc-length corridors, SAE J211 CFC
/// and Butterworth filters, curve comparison (N-RMSE, ISO/TS 18571 rating) and the
/// Mann-Whitney rank-sum test. CSV in and out, units in the column names (mm, ms, g, N, MPa).
/// Formulas and sources: src/data/README.md (SAE J211/1 (2007) appendix C, ISO/TS 18571:2014,
/// Mann & Whitney 1947, the reference data's `skin_tension_experiments.definitions`).
///
/// Sample runs:
///   dermadyn point --steps 200 --out t.csv && dermadyn data metrics t.csv --out t.json
///   -> t.csv  23.67  1.6125  1.6125 failed-column  5.366  9.041  77.32
///      (UTS_MPa, lam_uts, lam_f, lam_f rule, strain energy MPa, E1_MPa, E2_MPa)
///   dermadyn data corridor a.csv b.csv c.csv --out corridor.csv
///   dermadyn data filter sled.csv --column accel_g --cfc 180 --out sled-cfc180.csv
///   dermadyn data filter sled.csv --column force_N --butterworth 4 --cutoff-hz 1000 --phaseless
///                        --out sled-bw.csv
///   dermadyn data compare test.csv model.csv --x time_ms --y force_N
///   dermadyn data ranksum --a 1.2,1.5,1.1 --b 2.0,2.4,1.9

#include "apps/commands.hpp"
#include "apps/metrics_json.hpp"
#include "data/butterworth.hpp"
#include "data/cfc_filter.hpp"
#include "data/corridor.hpp"
#include "data/interpolate.hpp"
#include "data/iso18571.hpp"
#include "data/nrmse.hpp"
#include "data/rank_sum.hpp"
#include "data/tension_metrics.hpp"
#include "io/input_error.hpp"
#include "io/output_file.hpp"
#include "io/table_checks.hpp"
#include "io/table_csv.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

namespace dermadyn::apps {
namespace {

const std::string stretch_col = "stretch";
const std::string stress_col = "eng_stress_MPa";

void write_json(const std::string& path, const nlohmann::json& j) {
  io::write_file(path, j.dump(2) + "\n");
}

bool is_json(const std::string& path) {
  return std::filesystem::path(path).extension() == ".json";
}

// ---- metrics ----------------------------------------------------------------------------

struct MetricsArgs {
  std::vector<std::string> files;
  std::optional<double> failure_stretch;
  std::string out;
};

/// A tension test's loading: the stretch rises row by row from a positive start (reversed or
/// unloading rows would give a negative energy and meaningless moduli).
data::TensionCurve read_tension(const std::string& path) {
  const io::Table t = io::read_table(path, {{stretch_col, stress_col}, stretch_col, 2});
  if (!(t.column(stretch_col).front() > 0.0)) {
    throw io::InputError(path, io::row_line(t, 0), stretch_col, "a positive stretch",
                         fmt::format("{}", t.column(stretch_col).front()));
  }
  return {t.column(stretch_col), t.column(stress_col),
          t.has("failed") ? t.column("failed") : std::vector<double>{}};
}

nlohmann::json metrics_json(const std::string& file, const data::TensionMetrics& m) {
  nlohmann::json j{{"file", file}};
  j.update(metrics_to_json(m));
  return j;
}

void write_metrics_csv(const std::string& path, const std::vector<data::TensionMetrics>& all) {
  std::vector<std::vector<double>> cols(6);
  for (const data::TensionMetrics& m : all) {
    const double row[] = {m.uts_MPa,         m.stretch_at_uts,
                          m.failure_stretch, m.strain_energy_mJ_per_mm3,
                          m.e1_MPa,          m.e2_MPa};
    for (std::size_t c = 0; c < cols.size(); ++c) {
      cols[c].push_back(row[c]);
    }
  }
  io::write_table(path,
                  {"uts_MPa", "stretch_at_uts", "failure_stretch", "strain_energy_mJ_per_mm3",
                   "e1_MPa", "e2_MPa"},
                  cols);
}

int run_metrics(const MetricsArgs& a) {
  std::vector<data::TensionMetrics> all;
  nlohmann::json j = nlohmann::json::array();
  for (const std::string& file : a.files) {
    all.push_back(data::tension_metrics(read_tension(file), a.failure_stretch));
    j.push_back(metrics_json(file, all.back()));
  }
  fmt::print("{:<28} {:>9} {:>8} {:>8} {:<14} {:>12} {:>9} {:>9}\n", "file", "UTS_MPa", "lam_uts",
             "lam_f", "lam_f_rule", "energy_MPa", "E1_MPa", "E2_MPa");
  for (std::size_t i = 0; i < all.size(); ++i) {
    const data::TensionMetrics& m = all[i];
    fmt::print("{:<28} {:>9.4g} {:>8.4f} {:>8.4f} {:<14} {:>12.4g} {:>9.4g} {:>9.4g}\n",
               std::filesystem::path(a.files[i]).filename().string(), m.uts_MPa, m.stretch_at_uts,
               m.failure_stretch, data::rule_name(m.failure_rule), m.strain_energy_mJ_per_mm3,
               m.e1_MPa, m.e2_MPa);
  }
  if (!a.out.empty()) {
    if (is_json(a.out)) {
      write_json(a.out, a.files.size() == 1 ? j[0] : j);
    } else {
      write_metrics_csv(a.out, all);
    }
    fmt::print("wrote {}\n", a.out);
  }
  return 0;
}

// ---- corridor ---------------------------------------------------------------------------

struct CorridorArgs {
  std::vector<std::string> files;
  std::size_t points = 100;
  std::string out;
};

int run_corridor(const CorridorArgs& a) {
  std::vector<data::XyCurve> curves;
  for (const std::string& file : a.files) {
    const io::Table t = io::read_table(file, {{stretch_col, stress_col}, "", 2});
    curves.push_back({t.column(stretch_col), t.column(stress_col)});
  }
  const data::Corridor c = data::arc_length_corridor(curves, a.points);
  io::write_table(
      a.out,
      {"average_stretch", "average_eng_stress_MPa", "upper_stretch", "upper_eng_stress_MPa",
       "lower_stretch", "lower_eng_stress_MPa", "sd_stretch", "sd_eng_stress_MPa"},
      {c.average.x, c.average.y, c.upper.x, c.upper.y, c.lower.x, c.lower.y, c.sd_x, c.sd_y});
  fmt::print("corridor of {} curves, {} points{}; wrote {}\n", curves.size(), c.average.x.size(),
             c.post_uts ? " (loading and post-UTS parts)"
                        : " (loading part only: a curve ends at its UTS)",
             a.out);
  return 0;
}

// ---- filter -----------------------------------------------------------------------------

struct FilterArgs {
  std::string file;
  std::string column;
  std::string time_column = "time_ms";
  std::optional<int> cfc;
  std::optional<int> order;
  std::optional<double> cutoff_hz;
  bool phaseless = false;
  std::optional<double> resample_ms;
  std::string name;
  std::string out;
};

/// The time and the column linearly interpolated onto a uniform step from the first time
/// (a solver history's rows fall on the first cycle past each interval, not on a grid).
io::Table resampled(const io::Table& t, const std::string& time, const std::string& column,
                    double step_ms) {
  const std::vector<double>& x = t.column(time);
  const double span = x.back() - x.front();
  if (!(step_ms > 0.0) || !std::isfinite(step_ms) || span / step_ms > 1e7) {
    throw std::invalid_argument(fmt::format(
        "--resample-ms: expected a step > 0 ms with at most 1e7 samples over the {:g} ms of "
        "{}, found {}",
        span, t.path, step_ms));
  }
  const auto count = static_cast<std::size_t>(std::floor(span / step_ms * (1.0 + 1e-12))) + 1;
  if (count < 2) {
    throw std::invalid_argument(fmt::format(
        "--resample-ms: expected a step below the {:g} ms of {}, found {}", span, t.path, step_ms));
  }
  std::vector<double> grid(count);
  for (std::size_t i = 0; i < count; ++i) {
    grid[i] = x.front() + double(i) * step_ms;
  }
  io::Table out{
      t.path, {time, column}, {grid, data::interpolate_all(x, t.column(column), grid)}, {}};
  return out;
}

int run_filter(const FilterArgs& a) {
  if (a.cfc.has_value() == a.order.has_value() || a.order.has_value() != a.cutoff_hz.has_value()) {
    throw std::invalid_argument(
        "filter: expected either --cfc CLASS or --butterworth ORDER with --cutoff-hz F");
  }
  io::Table t = io::read_table(
      a.file, {{a.time_column, a.column}, a.time_column, 2, a.resample_ms.has_value()});
  if (a.resample_ms) {
    t = resampled(t, a.time_column, a.column, *a.resample_ms);
  }
  const double fs = 1000.0 / io::uniform_step(t, a.time_column); // ms -> Hz
  const std::vector<double>& x = t.column(a.column);
  std::vector<double> y;
  std::string label;
  if (a.cfc) {
    const data::Cfc cfc = data::parse_cfc(*a.cfc);
    y = data::cfc_filter(x, fs, cfc);
    label = fmt::format("cfc{}", *a.cfc);
  } else {
    const data::Sections s = data::butterworth_lowpass(*a.order, *a.cutoff_hz, fs);
    y = a.phaseless ? data::filter_phaseless(s, x, data::butterworth_padding(*a.cutoff_hz, fs))
                    : data::filter_forward(s, x);
    label = fmt::format("butterworth{}_{:g}Hz{}", *a.order, *a.cutoff_hz,
                        a.phaseless ? "_phaseless" : "");
  }
  const std::string name = a.name.empty() ? label + "_" + a.column : a.name;
  t.names.push_back(name);
  t.columns.push_back(y);
  io::write_table(a.out, t.names, t.columns);
  fmt::print("{}: {} at {:g} Hz sampling -> column {}; wrote {}\n", a.file, label, fs, name, a.out);
  return 0;
}

// ---- compare ----------------------------------------------------------------------------

struct CompareArgs {
  std::string reference;
  std::string compared;
  std::string x;
  std::string y;
  std::size_t points = 0;
  std::string out;
};

data::XyCurve read_xy(const std::string& path, const std::string& x, const std::string& y) {
  const io::Table t = io::read_table(path, {{x, y}, x, 2});
  return {t.column(x), t.column(y)};
}

/// Points of the rating grid: the reference's points in the common range, 100 to 4000.
std::size_t rating_points(const data::XyCurve& ref, const data::XyCurve& cmp) {
  const data::CommonRange r = data::common_range(ref, cmp);
  std::size_t n = 0;
  for (const double v : ref.x) {
    n += (v >= r.first && v <= r.last) ? 1 : 0;
  }
  return std::clamp<std::size_t>(n, 100, 4000);
}

int run_compare(const CompareArgs& a) {
  const data::XyCurve ref = read_xy(a.reference, a.x, a.y);
  const data::XyCurve cmp = read_xy(a.compared, a.x, a.y);
  const double e = data::nrmse(ref, cmp);
  const std::size_t points = a.points > 0 ? a.points : rating_points(ref, cmp);
  const data::Iso18571Rating r = data::iso18571_rating(ref, cmp, points);
  fmt::print("{} (reference) vs {}, {} over {}:\n", a.reference, a.compared, a.y, a.x);
  fmt::print("  N-RMSE                {:.4f} ({:.2f} %)\n", e, 100.0 * e);
  fmt::print("  ISO/TS 18571 rating   {:.4f} ({}) on {} points\n", r.total,
             data::iso18571_grade(r.total), points);
  fmt::print("    corridor  {:.4f}\n    phase     {:.4f} (shift {} points)\n", r.corridor, r.phase,
             r.shift_points);
  fmt::print("    magnitude {:.4f} (error {:.4f})\n    slope     {:.4f} (error {:.4f})\n",
             r.magnitude, r.magnitude_error, r.slope, r.slope_error);
  if (!a.out.empty()) {
    write_json(a.out, {{"reference", a.reference},
                       {"compared", a.compared},
                       {"x", a.x},
                       {"y", a.y},
                       {"nrmse", e},
                       {"iso18571_total", r.total},
                       {"iso18571_grade", data::iso18571_grade(r.total)},
                       {"corridor", r.corridor},
                       {"phase", r.phase},
                       {"magnitude", r.magnitude},
                       {"slope", r.slope},
                       {"shift_points", r.shift_points},
                       {"magnitude_error", r.magnitude_error},
                       {"slope_error", r.slope_error},
                       {"points", points}});
    fmt::print("wrote {}\n", a.out);
  }
  return 0;
}

// ---- ranksum ----------------------------------------------------------------------------

struct RankSumArgs {
  std::vector<double> a;
  std::vector<double> b;
  std::vector<std::string> files;
  std::string column;
};

int run_ranksum(const RankSumArgs& args) {
  std::vector<double> a = args.a;
  std::vector<double> b = args.b;
  if (!args.files.empty()) {
    if (args.files.size() != 2 || args.column.empty() || !a.empty() || !b.empty()) {
      throw std::invalid_argument(
          "ranksum: expected --a LIST --b LIST, or two CSV files with --column NAME");
    }
    a = io::read_table(args.files[0], {{args.column}, "", 1}).column(args.column);
    b = io::read_table(args.files[1], {{args.column}, "", 1}).column(args.column);
  }
  const data::RankSumResult r = data::rank_sum_test(a, b);
  fmt::print("Mann-Whitney U: n_a = {}, n_b = {}, U_a = {:g}, U_b = {:g}\n", a.size(), b.size(),
             r.u_a, r.u_b);
  if (r.method == data::RankSumMethod::exact) {
    fmt::print("two-sided p = {:.6g} (exact null distribution)\n", r.p_two_sided);
  } else {
    fmt::print("two-sided p = {:.6g} (normal approximation, z = {:.4f}{})\n", r.p_two_sided, r.z,
               r.ties ? ", tie-corrected" : "");
  }
  return 0;
}

// ---- registration -----------------------------------------------------------------------

void add_metrics(CLI::App* data, Action& action) {
  auto a = std::make_shared<MetricsArgs>();
  CLI::App* cmd = data->add_subcommand(
      "metrics", "UTS, strain energy, E1, E2, lam_uts, lam_f of stretch,eng_stress_MPa curves");
  cmd->add_option("curves", a->files, "CSV files with stretch,eng_stress_MPa[,failed]")->required();
  cmd->add_option("--failure-stretch", a->failure_stretch, "lam_f, overriding the rules");
  cmd->add_option("--out", a->out, "write the metrics to FILE.json or FILE.csv");
  cmd->callback([a, &action] { action = [a] { return run_metrics(*a); }; });
}

void add_corridor(CLI::App* data, Action& action) {
  auto a = std::make_shared<CorridorArgs>();
  CLI::App* cmd = data->add_subcommand(
      "corridor", "Average and bounds of stress-stretch curves (arc length, pivot at UTS)");
  cmd->add_option("curves", a->files, "CSV files with stretch,eng_stress_MPa")->required();
  cmd->add_option("--points", a->points, "points per part (loading, post-UTS)")
      ->capture_default_str()
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--out", a->out, "output CSV file")->required();
  cmd->callback([a, &action] { action = [a] { return run_corridor(*a); }; });
}

void add_filter(CLI::App* data, Action& action) {
  auto a = std::make_shared<FilterArgs>();
  CLI::App* cmd = data->add_subcommand(
      "filter", "SAE J211 CFC (phaseless) or Butterworth low pass of one column");
  cmd->add_option("file", a->file, "CSV file with a uniformly sampled time column")->required();
  cmd->add_option("--column", a->column, "column to filter")->required();
  cmd->add_option("--time-column", a->time_column, "time column, ms")->capture_default_str();
  cmd->add_option("--cfc", a->cfc, "channel frequency class: 60, 180, 600 or 1000");
  cmd->add_option("--butterworth", a->order, "Butterworth order");
  cmd->add_option("--cutoff-hz", a->cutoff_hz, "Butterworth -3 dB frequency, Hz");
  cmd->add_flag("--phaseless", a->phaseless, "run the Butterworth filter forward and backward");
  cmd->add_option("--resample-ms", a->resample_ms,
                  "first interpolate the time and the column onto this uniform step, ms (a "
                  "history.csv); the output then holds those two and the filtered one");
  cmd->add_option("--name", a->name, "name of the new column (default e.g. cfc180_COLUMN)");
  cmd->add_option("--out", a->out, "output CSV file: the input columns and the filtered one")
      ->required();
  cmd->callback([a, &action] { action = [a] { return run_filter(*a); }; });
}

void add_compare(CLI::App* data, Action& action) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd =
      data->add_subcommand("compare", "N-RMSE and ISO/TS 18571 rating of B against reference A");
  cmd->add_option("reference", a->reference, "reference CSV (e.g. the test)")->required();
  cmd->add_option("compared", a->compared, "compared CSV (e.g. the model)")->required();
  cmd->add_option("--x", a->x, "x column, strictly increasing")->required();
  cmd->add_option("--y", a->y, "y column")->required();
  cmd->add_option("--points", a->points,
                  "points of the ISO rating grid (default: the reference's, 100 to 4000)");
  cmd->add_option("--out", a->out, "write the results to FILE.json");
  cmd->callback([a, &action] { action = [a] { return run_compare(*a); }; });
}

void add_ranksum(CLI::App* data, Action& action) {
  auto a = std::make_shared<RankSumArgs>();
  CLI::App* cmd = data->add_subcommand("ranksum", "Mann-Whitney U test, two-sided p");
  cmd->add_option("--a", a->a, "first sample, comma list")->delimiter(',');
  cmd->add_option("--b", a->b, "second sample, comma list")->delimiter(',');
  cmd->add_option("files", a->files, "two CSV files (instead of --a, --b)");
  cmd->add_option("--column", a->column, "the column of the CSV files");
  cmd->callback([a, &action] { action = [a] { return run_ranksum(*a); }; });
}

} // namespace

void add_data_command(CLI::App& app, Action& action) {
  CLI::App* data = app.add_subcommand(
      "data", "Test data: reduce, metrics, corridors, filters, compare, ranksum");
  data->require_subcommand(1);
  add_reduce_command(data, action);
  add_metrics(data, action);
  add_corridor(data, action);
  add_filter(data, action);
  add_compare(data, action);
  add_ranksum(data, action);
}

} // namespace dermadyn::apps
