#include "fit/qlv_fit.hpp"

#include "fit/record_errors.hpp"
#include "fit/tangent.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numeric>
#include <optional>

namespace dermadyn::fit {
namespace {

constexpr double kPenalty = 1.0e30;

/// Parameters of a trial vector x = [mu_1..mu_N, alpha_1..alpha_N, G_1..G_P].
material::QlvOgdenDamageParameters trial(const std::vector<double>& x, const QlvFitOptions& o) {
  material::QlvOgdenDamageParameters p = o.base;
  const auto n = static_cast<std::size_t>(o.ogden_terms);
  p.ogden.terms.clear();
  for (std::size_t j = 0; j < n; ++j) {
    p.ogden.terms.push_back({x[j], x[n + j]});
  }
  // The augmented Lagrangian visits points with sum G slightly above 1, where the law does not
  // exist: those are scaled back onto sum G = 1, a continuous extension of the objective (a
  // penalty jump there stalls BOBYQA's quadratic models).
  double sum_g = 0.0;
  for (std::size_t i = 0; i < o.prony_rates_per_s.size(); ++i) {
    sum_g += x[2 * n + i];
  }
  const double shrink = sum_g > 1.0 ? (1.0 - 1e-12) / sum_g : 1.0;
  p.prony.terms.clear();
  for (std::size_t i = 0; i < o.prony_rates_per_s.size(); ++i) {
    p.prony.terms.push_back({shrink * x[2 * n + i], o.prony_rates_per_s[i] * 1.0e-3});
  }
  p.switches = {true, false, false};
  return p;
}

/// sum |sigma| over the curve's points, each weighted by the samples it stands for.
double sum_abs(const LabCurve& c) {
  double s = 0.0;
  for (std::size_t i = 0; i < c.true_stress_MPa.size(); ++i) {
    s += c.weight_of(i) * std::abs(c.true_stress_MPa[i]);
  }
  return s;
}

/// Bounds of one Ogden term under the sign rule: |mu| in [1e-4, 10] MPa, |alpha| in [0.5, 30].
void ogden_bounds(SignRule rule, std::pair<double, double>& mu, std::pair<double, double>& alpha) {
  const bool mu_pos = rule == SignRule::mu_positive || rule == SignRule::all_positive;
  const bool alpha_pos = rule == SignRule::alpha_positive || rule == SignRule::all_positive;
  const bool negative = rule == SignRule::all_negative;
  mu = mu_pos ? std::pair{1e-4, 10.0} : negative ? std::pair{-10.0, -1e-4} : std::pair{-10.0, 10.0};
  alpha = alpha_pos  ? std::pair{0.5, 30.0}
          : negative ? std::pair{-30.0, -0.5}
                     : std::pair{-30.0, 30.0};
}

void check_options(const std::vector<LabCurve>& relaxation, const std::vector<LabCurve>& tension,
                   const QlvFitOptions& o) {
  if (relaxation.empty() || tension.empty()) {
    throw std::invalid_argument(fmt::format(
        "fit qlv: expected at least one relaxation and one tension curve, found {} and {}",
        relaxation.size(), tension.size()));
  }
  if (o.ogden_terms < 1 || o.ogden_terms > 4 || o.prony_rates_per_s.empty()) {
    throw std::invalid_argument(fmt::format(
        "fit qlv: expected 1 to 4 Ogden terms and at least one Prony rate, found {} and {}",
        o.ogden_terms, o.prony_rates_per_s.size()));
  }
}

/// The search: mu_j, alpha_j within the sign rule's bounds, G_i in [0, 1]; sum mu alpha > 0 and
/// sum G <= 1 as constraints; trust-region radii on the scale of the answer.
Problem search_space(const QlvFitOptions& o) {
  const auto n = static_cast<std::size_t>(o.ogden_terms);
  const std::size_t np = o.prony_rates_per_s.size();
  Problem problem;
  std::pair<double, double> mu;
  std::pair<double, double> alpha;
  ogden_bounds(o.signs, mu, alpha);
  for (std::size_t j = 0; j < n; ++j) {
    problem.lower.push_back(mu.first);
    problem.upper.push_back(mu.second);
  }
  for (std::size_t j = 0; j < n; ++j) {
    problem.lower.push_back(alpha.first);
    problem.upper.push_back(alpha.second);
  }
  for (std::size_t i = 0; i < np; ++i) {
    problem.lower.push_back(0.0);
    problem.upper.push_back(1.0);
  }
  // Trust-region radii on the scale of the answer, not of the bounds: a 2 MPa first step on mu
  // from a start near 0.4 MPa throws the local model into absurd stresses.
  problem.initial_step.assign(n, 0.05);
  problem.initial_step.insert(problem.initial_step.end(), n, 1.0);
  problem.initial_step.insert(problem.initial_step.end(), np, 0.05);
  problem.inequalities.push_back([n](const std::vector<double>& x) { // sum mu alpha > 0
    double s = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      s += x[j] * x[n + j];
    }
    return 1e-6 - s;
  });
  problem.inequalities.push_back([n, np](const std::vector<double>& x) { // sum G <= 1
    return std::accumulate(x.begin() + static_cast<std::ptrdiff_t>(2 * n),
                           x.begin() + static_cast<std::ptrdiff_t>(2 * n + np), 0.0) -
           1.0;
  });
  // Starts with mu_j alpha_j < 0 (half the box under --signs free) lie where the law is not
  // defined: flip alpha's sign to mu's (inside the bounds, which are symmetric then).
  problem.repair = [n](std::vector<double>& x) {
    for (std::size_t j = 0; j < n; ++j) {
      if (x[j] * x[n + j] < 0.0) {
        x[n + j] = -x[n + j];
      }
    }
  };
  return problem;
}

/// The base set as the first start when it has the same shape (a published set is where a lab
/// begins), clamped into the bounds.
void add_base_start(Problem& problem, const QlvFitOptions& o) {
  const auto n = static_cast<std::size_t>(o.ogden_terms);
  const std::size_t np = o.prony_rates_per_s.size();
  if (o.base.ogden.terms.size() == n && o.base.prony.terms.size() == np) {
    std::vector<double> guess;
    for (const material::OgdenTerm& t : o.base.ogden.terms) {
      guess.push_back(t.mu_MPa);
    }
    for (const material::OgdenTerm& t : o.base.ogden.terms) {
      guess.push_back(t.alpha);
    }
    for (const material::PronyTerm& t : o.base.prony.terms) {
      guess.push_back(t.g);
    }
    for (std::size_t i = 0; i < guess.size(); ++i) {
      guess[i] = std::clamp(guess[i], problem.lower[i], problem.upper[i]);
    }
    problem.initial_guesses.push_back(std::move(guess));
  }
}

/// The fitted parameters and every curve's model response and N-RMSE (tension: over the part
/// fitted; the response over the whole curve).
QlvFit fitted(const Minimum& best, const QlvFitOptions& o, const std::vector<LabCurve>& sr,
              const std::vector<LabCurve>& tension, const std::vector<LabCurve>& dt) {
  QlvFit out;
  out.parameters = trial(best.x, o);
  out.objective = best.value;
  out.evaluations = best.evaluations;
  const material::Material law = material::QlvOgdenDamage(out.parameters);
  for (const LabCurve& c : sr) {
    std::vector<double> model = replay(law, c);
    out.curves.push_back({c.path, c.family, c.true_stress_MPa.size(),
                          nrmse(model, c.true_stress_MPa), std::move(model)});
  }
  for (std::size_t k = 0; k < tension.size(); ++k) { // the model over the whole curve
    std::vector<double> model = replay(law, tension[k]);
    const std::size_t fitted = dt[k].true_stress_MPa.size();
    const std::vector<double> head(
        model.begin(), model.begin() + static_cast<std::ptrdiff_t>(std::min(fitted, model.size())));
    out.curves.push_back({tension[k].path, Family::tension, fitted,
                          nrmse(head, dt[k].true_stress_MPa), std::move(model)});
  }
  return out;
}

/// The search's curves (thinned), their weights and the residuals of a trial vector: one
/// residual per searched point, relaxation curves first; the objective sum_i a_i r_i^2 with
/// a_i = w_family c_curve m_i (m_i: the samples a thinned point stands for; c_curve: 1, or the
/// family's mean sample count over the curve's under equal curve weights).
struct Replays {
  std::vector<LabCurve> curves;
  std::vector<double> family_weight; ///< w_SR or w_DT, per curve
  std::vector<double> curve_factor;  ///< c, per curve
  std::vector<double> a;             ///< per point, all curves
  double scale = 1.0;                ///< keeps the objective near 1
  const QlvFitOptions& o;

  Replays(const std::vector<LabCurve>& sr, const std::vector<LabCurve>& dt,
          const QlvFitOptions& opt)
      : o(opt) {
    const std::size_t n_sr = sr.size();
    for (const LabCurve& c : sr) {
      curves.push_back(thinned(c, o.thin_fraction));
    }
    for (const LabCurve& c : dt) {
      curves.push_back(thinned(c, o.thin_fraction));
    }
    std::vector<double> samples;
    for (const LabCurve& c : curves) {
      double m = 0.0;
      for (std::size_t i = 0; i < c.time_ms.size(); ++i) {
        m += c.weight_of(i);
      }
      samples.push_back(m);
    }
    const auto family_mean = [&](std::size_t first, std::size_t last) {
      return std::accumulate(samples.begin() + static_cast<std::ptrdiff_t>(first),
                             samples.begin() + static_cast<std::ptrdiff_t>(last), 0.0) /
             static_cast<double>(last - first);
    };
    const double mean_sr = family_mean(0, n_sr);
    const double mean_dt = family_mean(n_sr, curves.size());
    double s_sr = 0.0; // sum |sigma| of each family, each curve's scaled by its factor
    double s_dt = 0.0;
    for (std::size_t k = 0; k < curves.size(); ++k) {
      const double mean = k < n_sr ? mean_sr : mean_dt;
      curve_factor.push_back(o.equal_curve_weights ? mean / samples[k] : 1.0);
      (k < n_sr ? s_sr : s_dt) += curve_factor[k] * sum_abs(curves[k]);
    }
    const double w_sr = std::max(s_sr, s_dt) / s_sr;
    const double w_dt = std::max(s_sr, s_dt) / s_dt;
    scale = 1.0 / (w_sr * s_sr + w_dt * s_dt);
    for (std::size_t k = 0; k < curves.size(); ++k) {
      family_weight.push_back(k < n_sr ? w_sr : w_dt);
      for (std::size_t i = 0; i < curves[k].time_ms.size(); ++i) {
        a.push_back(family_weight[k] * curve_factor[k] * curves[k].weight_of(i));
      }
    }
  }

  /// The residuals (model - data) at x; shorter when the law cannot follow a curve or does
  /// not accept x.
  [[nodiscard]] std::vector<double> residuals(const std::vector<double>& x) const {
    std::optional<material::Material> law;
    try {
      law.emplace(material::QlvOgdenDamage(trial(x, o)));
    } catch (const std::exception&) {
      return {}; // outside what the law accepts (e.g. mu = 0)
    }
    std::vector<double> r;
    r.reserve(a.size());
    for (const LabCurve& c : curves) {
      const std::vector<double> model = replay(*law, c);
      if (model.size() < c.true_stress_MPa.size()) {
        return r;
      }
      for (std::size_t i = 0; i < model.size(); ++i) {
        r.push_back(model[i] - c.true_stress_MPa[i]);
      }
    }
    return r;
  }

  [[nodiscard]] double objective(const std::vector<double>& x) const {
    const std::vector<double> r = residuals(x);
    if (r.size() < a.size()) {
      return kPenalty;
    }
    double j = 0.0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      j += a[i] * r[i] * r[i];
    }
    return j * scale;
  }

  /// The linearised intervals at the fit: each curve's residual variance and autocorrelation
  /// time from its whole record (the fitted part), b_i = (w c)^2 m_i sigma_i^2 tau with
  /// sigma_i^2 the residuals' mean square near the point (local_variance()); and the
  /// errors each record declares whole (its gauge length, its section), propagated.
  [[nodiscard]] Uncertainty intervals(const QlvFit& fit, const std::vector<LabCurve>& sr,
                                      const std::vector<LabCurve>& dt,
                                      const Problem& problem) const {
    LinearisedProblem lp = linearised(fit.x, problem);
    for (std::size_t k = 0; k < curves.size(); ++k) {
      const std::vector<double>& data =
          k < sr.size() ? sr[k].true_stress_MPa : dt[k - sr.size()].true_stress_MPa;
      const std::vector<double>& model = fit.curves[k].model_stress_MPa;
      std::vector<double> r(data.size());
      for (std::size_t i = 0; i < data.size() && i < model.size(); ++i) {
        r[i] = model[i] - data[i];
      }
      const ResidualStatistics st = residual_statistics(r);
      const std::vector<double> local = local_variance(r);
      const std::vector<double>& time = k < sr.size() ? sr[k].time_ms : dt[k - sr.size()].time_ms;
      const double wc = family_weight[k] * curve_factor[k];
      for (std::size_t i = 0; i < curves[k].time_ms.size(); ++i) {
        // The residual's mean square where the point is: the sample at or after its time.
        const auto at = static_cast<std::size_t>(
            std::lower_bound(time.begin(), time.end(), curves[k].time_ms[i]) - time.begin());
        const double variance = local.empty() ? 0.0 : local[std::min(at, local.size() - 1)];
        lp.score_variance.push_back(wc * wc * curves[k].weight_of(i) * variance *
                                    st.correlation_samples);
      }
    }
    lp.systematic = record_systematic_errors(
        material::Material(material::QlvOgdenDamage(trial(fit.x, o))), curves);
    return linearised_intervals(lp, o.confidence);
  }

  /// The least-squares problem at x (score variances left to the caller).
  [[nodiscard]] LinearisedProblem linearised(const std::vector<double>& x,
                                             const Problem& problem) const {
    LinearisedProblem lp;
    lp.residuals = [this](const std::vector<double>& y) { return residuals(y); };
    lp.objective_weight = a;
    lp.x = x;
    lp.lower = problem.lower;
    lp.upper = problem.upper;
    for (const double h : problem.initial_step) {
      lp.step.push_back(1e-3 * h);
    }
    lp.names = qlv_parameter_names(o.ogden_terms, o.prony_rates_per_s.size());
    return lp;
  }

  /// The search's minimum finished by Gauss-Newton steps within the constraints.
  [[nodiscard]] std::vector<double> polished(const std::vector<double>& x,
                                             const Problem& problem) const {
    LinearisedProblem lp = linearised(x, problem);
    lp.score_variance.assign(a.size(), 0.0);
    const auto feasible_objective = [&](const std::vector<double>& y) {
      for (const Inequality& c : problem.inequalities) {
        if (c(y) > 0.0) {
          return std::numeric_limits<double>::infinity();
        }
      }
      return objective(y);
    };
    return gauss_newton_polish(lp, feasible_objective, 5);
  }
};

} // namespace

SignRule parse_signs(const std::string& text) {
  if (text == "free") {
    return SignRule::free;
  }
  if (text == "mu-positive") {
    return SignRule::mu_positive;
  }
  if (text == "alpha-positive") {
    return SignRule::alpha_positive;
  }
  if (text == "all-positive") {
    return SignRule::all_positive;
  }
  if (text == "all-negative") {
    return SignRule::all_negative;
  }
  throw std::invalid_argument(fmt::format(
      "--signs: expected free, mu-positive, alpha-positive, all-positive or all-negative, found "
      "'{}'",
      text));
}

std::vector<std::string> qlv_parameter_names(int ogden_terms, std::size_t prony_terms) {
  std::vector<std::string> names;
  for (int j = 1; j <= ogden_terms; ++j) {
    names.push_back(fmt::format("mu_{}_MPa", j));
  }
  for (int j = 1; j <= ogden_terms; ++j) {
    names.push_back(fmt::format("alpha_{}", j));
  }
  for (std::size_t i = 1; i <= prony_terms; ++i) {
    names.push_back(fmt::format("g_{}", i));
  }
  return names;
}

QlvFit fit_qlv(const std::vector<LabCurve>& relaxation, const std::vector<LabCurve>& tension,
               const QlvFitOptions& o) {
  check_options(relaxation, tension, o);
  // The fitted part of each curve, and the same thinned for the search.
  std::vector<LabCurve> dt_fitted;
  for (const LabCurve& c : tension) {
    dt_fitted.push_back(o.tension_range == TensionRange::all
                            ? c
                            : truncated(c, max_tangent_index(c.stretch, c.true_stress_MPa)));
  }
  const Replays replays(relaxation, dt_fitted, o);
  Problem problem = search_space(o);
  problem.objective = [&](const std::vector<double>& x) { return replays.objective(x); };
  add_base_start(problem, o);
  Minimum best = minimize(problem, o.search);
  best.x = replays.polished(best.x, problem);
  best.value = replays.objective(best.x);

  QlvFit out = fitted(best, o, relaxation, tension, dt_fitted);
  for (std::size_t k = 0; k < out.curves.size(); ++k) {
    out.curves[k].searched_points = replays.curves[k].time_ms.size();
  }
  out.x = best.x;
  out.uncertainty = replays.intervals(out, relaxation, dt_fitted, problem);
  return out;
}

} // namespace dermadyn::fit
