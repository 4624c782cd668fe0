#include "fit/lab_curve.hpp"

#include "data/thin.hpp"
#include "io/input_error.hpp"
#include "io/table_csv.hpp"
#include "point/driver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace dermadyn::fit {

LabCurve read_lab_curve(const std::string& path, Family family) {
  const io::Table t =
      io::read_table(path, {{"time_ms", "stretch", "true_stress_MPa"}, "time_ms", 3});
  LabCurve c{path, family, t.column("time_ms"), t.column("stretch"), t.column("true_stress_MPa")};
  if (std::abs(c.stretch.front() - 1.0) > 1e-9) {
    throw io::InputError(path, 2, "stretch", "the first row at stretch 1 (the unloaded specimen)",
                         fmt::format("{}", c.stretch.front()));
  }
  c.stretch.front() = 1.0;
  const double t0 = c.time_ms.front();
  for (double& t : c.time_ms) {
    t -= t0;
  }
  for (std::size_t i = 0; i < c.stretch.size(); ++i) {
    if (!(c.stretch[i] > 0.0)) {
      throw io::InputError(path, static_cast<int>(i) + 2, "stretch", "a positive stretch",
                           fmt::format("{}", c.stretch[i]));
    }
  }
  return c;
}

std::vector<double> replay(const material::Material& material, const LabCurve& curve) {
  const point::PointRun run =
      point::run_history(material, point::Lateral::free_uniaxial, curve.time_ms, curve.stretch);
  std::vector<double> stress;
  if (!run.error.empty()) {
    return stress; // the law could not follow the history
  }
  for (const point::PointRow& r : run.rows) {
    stress.push_back(r.true_stress_MPa);
  }
  return stress;
}

double nrmse(const std::vector<double>& model, const std::vector<double>& reference) {
  if (model.size() < reference.size() || reference.empty()) {
    return std::numeric_limits<double>::infinity();
  }
  double sse = 0.0;
  double mean = 0.0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    sse += (model[i] - reference[i]) * (model[i] - reference[i]);
    mean += std::abs(reference[i]);
  }
  const auto n = static_cast<double>(reference.size());
  return std::sqrt(sse / n) / (mean / n);
}

LabCurve truncated(const LabCurve& curve, std::size_t last) {
  LabCurve c = curve;
  const std::size_t n = std::min(last + 1, curve.time_ms.size());
  c.time_ms.resize(n);
  c.stretch.resize(n);
  c.true_stress_MPa.resize(n);
  if (!c.weight.empty()) {
    c.weight.resize(n);
  }
  return c;
}

LabCurve thinned(const LabCurve& curve, double fraction) {
  const std::size_t n = curve.time_ms.size();
  if (n <= kThinAbove || !(fraction > 0.0)) {
    return curve;
  }
  const auto [lo, hi] = std::minmax_element(curve.stretch.begin(), curve.stretch.end());
  double peak = 0.0;
  for (const double s : curve.true_stress_MPa) {
    peak = std::max(peak, std::abs(s));
  }
  const double stretch_tol = fraction * std::max(*hi - *lo, 1e-12);
  const double stress_tol = fraction * std::max(peak, 1e-12);
  const std::vector<std::size_t> kept = data::thin(
      curve.time_ms, {{&curve.stretch, stretch_tol}, {&curve.true_stress_MPa, stress_tol}});
  LabCurve c{curve.path, curve.family, {}, {}, {}, {}};
  for (std::size_t s = 0; s < kept.size(); ++s) {
    const std::size_t k = kept[s];
    c.time_ms.push_back(curve.time_ms[k]);
    c.stretch.push_back(curve.stretch[k]);
    c.true_stress_MPa.push_back(curve.true_stress_MPa[k]);
    const double before = s == 0 ? 0.5 : 0.5 * double(k - kept[s - 1]);
    const double after = s + 1 == kept.size() ? 0.5 : 0.5 * double(kept[s + 1] - k);
    c.weight.push_back(before + after); // the weights sum to the record's n points
  }
  return c;
}

} // namespace dermadyn::fit
