#pragma once
/// @file fit_report.hpp
/// The parameters' intervals and correlations of a `dermadyn fit qlv` set: as a provenance
/// block of its material file, as a table on the terminal, and as the fit report OUT.report.md
/// (the parameter table, the correlations, the curves' errors, and the plot OUT.png that
/// scripts/plot_fit.py draws: data against model per curve and the residuals over time).

#include "apps/fit_common.hpp"
#include "fit/qlv_fit.hpp"

#include <string>
#include <vector>

namespace dermadyn::apps {

/// What the report says about how the set was made.
struct ReportContext {
  std::string which; ///< "average", "upper bound", "lower bound"
  std::string options;
  double wall_s;
  std::vector<double> prony_rates_per_s;
};

/// The `uncertainty:` block (indented under provenance): method, confidence, each parameter's
/// value, standard error and interval, and the correlation matrix; NaN as YAML's .nan.
[[nodiscard]] std::string uncertainty_yaml(const fit::Uncertainty& u);

/// The parameter table on stdout, and the pairs correlated beyond |r| 0.9.
void print_intervals(const fit::Uncertainty& u, const std::vector<double>& prony_rates_per_s);

/// Writes OUT.report.md.
void write_report(const std::string& out, const ReportContext& context, const fit::QlvFit& fit,
                  const std::vector<CurveReport>& curves);

} // namespace dermadyn::apps
