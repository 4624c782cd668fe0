#pragma once
/// @file fit_common.hpp
/// What the `dermadyn fit` subcommands share: their options, the material file with its
/// provenance block, and the data and model curves written next to it for plotting.

#include "fit/lab_curve.hpp"
#include "material/material.hpp"
#include "material/qlv_ogden_damage.hpp"

#include <string>
#include <utility>
#include <vector>

namespace dermadyn::apps {

/// The options of every `dermadyn fit` subcommand (one set, filled by whichever runs).
struct FitArgs {
  std::vector<std::string> relaxation;
  std::vector<std::string> tension;
  std::string one_tension;
  std::string compression;
  std::string params;
  std::string base = "skin-average";
  int ogden_terms = 1;
  std::string signs = "free";
  std::vector<double> prony_rates{0.1, 1.0, 10.0, 100.0, 1000.0};
  std::string tension_range = "max-tangent";
  int starts = 8;
  int max_evaluations = 4000;
  double thin_percent = 0.1;
  std::string combine = "all";
  bool bounds = false;
  std::string intervals = "linearised";
  int resamples = 200;
  double confidence = 0.95;
  bool no_plots = false;
  std::string python = "/usr/bin/python3";
  std::string points;
  std::string x_column = "x";
  std::string y_column = "y";
  std::string material = "skin-average";
  double noise_percent = 2.0;
  unsigned long long seed = 1;
  std::string out;
};

/// A YAML double-quoted scalar's content: backslashes and quotes escaped.
[[nodiscard]] std::string escaped(const std::string& text);

/// The time now, ISO 8601 in UTC.
[[nodiscard]] std::string utc_now();

/// The QLV-Ogden parameters of built-in set or file `which`; io::InputError naming `flag` for
/// another law.
[[nodiscard]] material::QlvOgdenDamageParameters skin_parameters(const std::string& which,
                                                                 const char* flag);

/// One line per curve: "file: N-RMSE x.xx % over n points".
struct CurveReport {
  std::string path;
  double nrmse;
  std::size_t points;
  std::size_t searched_points = 0; ///< fewer than `points`: the search ran on them, thinned
};

/// A curve and the model's stress along it (shorter where the law stopped early).
using PlottedCurve = std::pair<const fit::LabCurve*, const std::vector<double>*>;

/// Writes `out` (the material file with a provenance block: tool, date, options, wall time,
/// each curve's N-RMSE, then `extra_provenance`, YAML indented under provenance) and
/// out.curves/NAME.csv (time_ms, stretch, true_stress_MPa, model_true_stress_MPa), and prints
/// each curve's N-RMSE and the plot command.
void write_result(const std::string& out, const std::string& tool, const std::string& options,
                  const material::Material& m, const std::vector<CurveReport>& errors,
                  double wall_s, const std::vector<PlottedCurve>& curves,
                  const std::string& extra_provenance = "");

/// The curves of `paths` (fit::read_lab_curve).
[[nodiscard]] std::vector<fit::LabCurve> read_all(const std::vector<std::string>& paths,
                                                  fit::Family family);

/// `dermadyn fit qlv` (fit_qlv_command.cpp): 0, or 1 when a plot failed.
int run_qlv(const FitArgs& a);

} // namespace dermadyn::apps
