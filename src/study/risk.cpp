// g++ 12 reports Eigen's AVX-512 kernels for dynamic-size matrices as "maybe uninitialized"
// (a false positive inside avx512fintrin.h; -Wuninitialized in the sanitizer build).
#if defined(__GNUC__) && !defined(__clang__) // GCC's own warning (clang, the fuzz build, lacks it)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

#include "study/risk.hpp"

#include "io/material_file.hpp"
#include "io/yaml_reader.hpp"
#include "point/driver.hpp"
#include "setups/sam.hpp"
#include "study/study_file.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <stdexcept>

namespace dermadyn::study {
namespace {

constexpr double kZ95 = 1.959963984540054; // the two-sided 95 % normal quantile

/// Greedily the columns (intercept first) that are not constant and add to the rank of the
/// centred design, keeping at least one observation more than parameters.
std::vector<std::size_t> usable_columns(const std::vector<std::vector<double>>& rows) {
  std::vector<std::size_t> kept{0};
  const std::size_t n = rows.size();
  for (std::size_t j = 1; j < rows.front().size(); ++j) {
    if (kept.size() + 2 > n) { // parameters (columns + sigma) < observations
      break;
    }
    std::vector<std::size_t> trial = kept;
    trial.push_back(j);
    Eigen::MatrixXd X(Eigen::Index(n), Eigen::Index(trial.size()));
    for (std::size_t c = 0; c < trial.size(); ++c) {
      double mean = 0.0;
      for (const auto& r : rows) {
        mean += r[trial[c]];
      }
      mean /= double(n);
      double scale = 0.0;
      for (const auto& r : rows) {
        scale = std::max(scale, std::abs(r[trial[c]] - mean));
      }
      for (std::size_t i = 0; i < n; ++i) {
        X(Eigen::Index(i), Eigen::Index(c)) =
            c == 0 ? 1.0 : (scale > 0.0 ? (rows[i][trial[c]] - mean) / scale : 0.0);
      }
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    qr.setThreshold(1e-8);
    if (qr.rank() == Eigen::Index(trial.size())) {
      kept = std::move(trial);
    }
  }
  return kept;
}

Estimate interval_of(double value, double sd, double (*map)(double)) {
  if (!std::isfinite(sd)) {
    return {map(value), NAN, NAN};
  }
  return {map(value), map(value - kZ95 * sd), map(value + kZ95 * sd)};
}

} // namespace

const std::vector<std::string>& risk_covariates() {
  static const std::vector<std::string> names{"intercept",
                                              "ln_sectional_density",
                                              "ln_sectional_density_sq",
                                              "cylinder",
                                              "skin_thickness_mm",
                                              "soft_tissue_depth_mm",
                                              "base_free",
                                              "skin_uts_MPa",
                                              "ln_sectional_density_x_depth_mm",
                                              "ln_sectional_density_x_uts_MPa",
                                              "ln_presented_area_cm2"};
  return names;
}

std::vector<double> covariate_values(const Impact& i) {
  const setups::sam::BodyRegion& r = setups::sam::body_region(i.region);
  const double ln_sd = std::log(sectional_density_g_cm2(i.mass_g, i.radius_mm));
  return {1.0,
          ln_sd,
          ln_sd * ln_sd,
          i.cylinder ? 1.0 : 0.0,
          r.skin_mm,
          r.adipose_mm + r.muscle_mm,
          i.base_free ? 1.0 : 0.0,
          i.skin_uts_MPa,
          ln_sd * (r.adipose_mm + r.muscle_mm),
          ln_sd * i.skin_uts_MPa,
          std::log(presented_area_cm2(i.radius_mm))};
}

double skin_uts_MPa(const std::string& skin) {
  static std::map<std::string, double> known;
  if (const auto it = known.find(skin); it != known.end()) {
    return it->second;
  }
  const point::PointRun run = point::run(io::resolve_material(skin), point::PathOptions{});
  return known[skin] = run.summary.uts_eng_MPa;
}

Impact configuration_impact(const StudyDefinition& study, int configuration, double mass_g) {
  const auto value = [&](std::string_view key) {
    return configuration_value(study, configuration, key);
  };
  const std::string region = value("region");
  return {mass_g,
          study.configurations[std::size_t(configuration)].impactor_radius_mm,
          value("impactor") == "cylinder",
          region,
          !setups::sam::base_held(value("base"), setups::sam::body_region(region)),
          skin_uts_MPa(value("material"))};
}

RiskFunction fit_risk(const StudyDefinition& study, const std::vector<Threshold>& thresholds,
                      std::optional<int> leave_out) {
  std::vector<std::vector<double>> rows;
  std::vector<std::pair<double, double>> bounds;
  std::vector<int> configs;
  for (const Threshold& t : thresholds) {
    if (t.configuration == leave_out || t.status == ThresholdStatus::incomplete ||
        t.status == ThresholdStatus::error) {
      continue;
    }
    const double r = study.configurations[std::size_t(t.configuration)].impactor_radius_mm;
    const auto e = [&](double v) { return energy_density_J_cm2(t.mass_g, v, r); };
    const double lo = t.status == ThresholdStatus::below_min ? 0.0 : e(t.lo_m_s);
    const double hi = t.status == ThresholdStatus::above_max ? INFINITY : e(t.hi_m_s);
    rows.push_back(covariate_values(configuration_impact(study, t.configuration, t.mass_g)));
    bounds.emplace_back(lo, hi);
    if (std::find(configs.begin(), configs.end(), t.configuration) == configs.end()) {
      configs.push_back(t.configuration);
    }
  }
  if (rows.size() < 2) {
    throw std::invalid_argument(fmt::format(
        "risk function: expected at least 2 thresholds (a configuration and mass with its "
        "bracket), found {}",
        rows.size()));
  }
  RiskFunction f;
  const std::vector<std::size_t> cols = usable_columns(rows);
  std::vector<fit::CensoredThreshold> data;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<double> x;
    for (const std::size_t c : cols) {
      x.push_back(rows[i][c]);
    }
    data.push_back({bounds[i].first, bounds[i].second, std::move(x)});
  }
  for (const std::size_t c : cols) {
    f.columns.push_back(risk_covariates()[c]);
  }
  f.fit = fit::fit_weibull_aft(data);
  for (std::size_t j = 1; j < risk_covariates().size(); ++j) {
    double lo = INFINITY;
    double hi = -INFINITY;
    for (const auto& r : rows) {
      lo = std::min(lo, r[j]);
      hi = std::max(hi, r[j]);
    }
    f.ranges.emplace_back(risk_covariates()[j], lo, hi);
  }
  f.energy_lo_J_cm2 = INFINITY;
  for (const auto& [lo, hi] : bounds) {
    f.energy_lo_J_cm2 = std::min(f.energy_lo_J_cm2, lo > 0.0 ? lo : hi);
    f.energy_hi_J_cm2 = std::max(f.energy_hi_J_cm2, std::isinf(hi) ? lo : hi);
  }
  f.provenance =
      fmt::format("study {} ({} configurations, {} thresholds{})", study.source, configs.size(),
                  rows.size(), leave_out ? ", one configuration left out" : "");
  f.configurations = int(configs.size());
  return f;
}

RiskAnswer risk_at(const RiskFunction& f, const Impact& impact, double velocity_m_s) {
  const std::vector<double> all = covariate_values(impact);
  const std::vector<std::string>& names = risk_covariates();
  RiskAnswer a;
  std::vector<double> x;
  for (const std::string& c : f.columns) {
    x.push_back(all[std::size_t(std::find(names.begin(), names.end(), c) - names.begin())]);
  }
  // Extrapolation: a covariate outside the data's range, or one the function left out (constant
  // in the study) that differs here. The square and the products follow from the others.
  for (std::size_t j = 1; j < names.size(); ++j) {
    const auto& [name, lo, hi] = f.ranges[j - 1];
    if (name.find("_sq") != std::string::npos || name.find("_x_") != std::string::npos) {
      continue;
    }
    const double v = all[j];
    const bool used = std::find(f.columns.begin(), f.columns.end(), name) != f.columns.end();
    const double tol = 1e-9 * std::max(1.0, std::abs(hi));
    if (v < lo - tol || v > hi + tol) {
      a.warnings.push_back(
          used ? fmt::format("{} = {:.4g} is outside the fitted range [{:.4g}, {:.4g}]: "
                             "extrapolated",
                             name, v, lo, hi)
               : fmt::format("{} = {:.4g}, but the study had only {:.4g}: the function does not "
                             "know this covariate's effect",
                             name, v, lo));
    }
  }
  const Eigen::Map<const Eigen::VectorXd> beta(f.fit.beta.data(), Eigen::Index(x.size()));
  const Eigen::Map<const Eigen::VectorXd> xv(x.data(), Eigen::Index(x.size()));
  const double mu = xv.dot(beta);
  const double sigma = std::exp(f.fit.log_sigma);
  const Eigen::Index p = Eigen::Index(x.size());
  const Eigen::MatrixXd& C = f.fit.covariance;
  const double e = energy_density_J_cm2(impact.mass_g, velocity_m_s, impact.radius_mm);
  a.energy_density_J_cm2 = e;
  if (e < f.energy_lo_J_cm2 || e > f.energy_hi_J_cm2) {
    a.warnings.push_back(fmt::format("energy density {:.4g} J/cm^2 is outside the study's "
                                     "thresholds [{:.4g}, {:.4g}]: the curve's tail",
                                     e, f.energy_lo_J_cm2, f.energy_hi_J_cm2));
  }
  // P: the linear predictor eta = (ln e - mu) / sigma; d eta / d beta = -x / sigma,
  // d eta / d ln sigma = -eta.
  const double eta = (std::log(e) - mu) / sigma;
  Eigen::VectorXd g(p + 1);
  g.head(p) = -xv / sigma;
  g(p) = -eta;
  const double sd_eta = std::sqrt(std::max(0.0, g.dot(C * g)));
  a.probability = interval_of(eta, sd_eta, [](double z) { return -std::expm1(-std::exp(z)); });
  // Velocity at risk q: ln e_q = mu + sigma w_q; v = sqrt(e_q / e(1 m/s)).
  const double per_v2 = energy_density_J_cm2(impact.mass_g, 1.0, impact.radius_mm);
  const auto velocity = [&](double q) {
    const double w = std::log(-std::log1p(-q));
    Eigen::VectorXd h(p + 1);
    h.head(p) = xv;
    h(p) = sigma * w;
    const double sd = std::sqrt(std::max(0.0, h.dot(C * h)));
    const Estimate ln_e = interval_of(mu + sigma * w, sd, [](double v) { return v; });
    const auto v = [&](double l) { return std::sqrt(std::exp(l) / per_v2); };
    return Estimate{v(ln_e.value), v(ln_e.lo), v(ln_e.hi)};
  };
  a.velocity_10_m_s = velocity(0.1);
  a.velocity_50_m_s = velocity(0.5);
  a.velocity_90_m_s = velocity(0.9);
  return a;
}

std::string risk_yaml(const RiskFunction& f) {
  const auto list = [](const auto& values) {
    std::vector<std::string> t;
    for (const double v : values) {
      t.push_back(fmt::format("{:.17g}", v));
    }
    return fmt::format("[{}]", fmt::join(t, ", "));
  };
  std::vector<double> cov(f.fit.covariance.data(),
                          f.fit.covariance.data() + f.fit.covariance.size());
  std::string out =
      "# dermadyn risk function (issue 28): P(open skin injury) = 1 - exp(-exp((ln e - x.beta) "
      "/ sigma)),\n# e the impact's energy density (J/cm^2), x the covariates below; "
      "dermadyn risk --function FILE\n";
  out += fmt::format("model: weibull-aft\nresponse: energy_density_J_cm2\n");
  out += fmt::format("provenance: \"{}\"\n", f.provenance);
  out +=
      fmt::format("configurations: {}\nobservations: {}\n", f.configurations, f.fit.observations);
  out += fmt::format("log_likelihood: {:.17g}\naic: {:.17g}\n", f.fit.log_likelihood, f.fit.aic);
  out += fmt::format("columns: [{}]\n", fmt::join(f.columns, ", "));
  out += fmt::format("beta: {}\nlog_sigma: {:.17g}\n", list(f.fit.beta), f.fit.log_sigma);
  out += fmt::format("covariance: {}  # of (beta..., log_sigma), column-major\n", list(cov));
  out += fmt::format("energy_density_range_J_cm2: {}\n",
                     list(std::vector<double>{f.energy_lo_J_cm2, f.energy_hi_J_cm2}));
  out += "ranges:  # of each candidate covariate in the study\n";
  for (const auto& [name, lo, hi] : f.ranges) {
    out += fmt::format("  {}: {}\n", name, list(std::vector<double>{lo, hi}));
  }
  return out;
}

RiskFunction read_risk_yaml(const std::filesystem::path& path) {
  const io::YamlFile file(path.string());
  const io::YamlMap root = file.root();
  root.allow_only({"model", "response", "provenance", "configurations", "observations",
                   "log_likelihood", "aic", "columns", "beta", "log_sigma", "covariance",
                   "energy_density_range_J_cm2", "ranges"});
  if (root.text("model") != "weibull-aft") {
    root.fail("model", "weibull-aft", root.text("model"));
  }
  RiskFunction f;
  f.provenance = root.text("provenance");
  f.configurations = int(root.number("configurations"));
  f.fit.observations = int(root.number("observations"));
  f.fit.log_likelihood = root.number("log_likelihood");
  f.fit.aic = root.number("aic");
  const YAML::Node columns = file.document()["columns"];
  if (!columns.IsSequence() || columns.size() == 0) {
    root.fail("columns", "a list of covariate names", io::describe(columns));
  }
  const std::vector<std::string>& names = risk_covariates();
  for (const YAML::Node& c : columns) {
    const std::string name = c.as<std::string>();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      root.fail("columns", fmt::format("covariates of {}", fmt::join(names, ", ")), name);
    }
    f.columns.push_back(name);
  }
  f.fit.beta = root.numbers("beta");
  if (f.fit.beta.size() != f.columns.size()) {
    root.fail("beta", fmt::format("{} coefficients (one per column)", f.columns.size()),
              fmt::format("{}", f.fit.beta.size()));
  }
  f.fit.log_sigma = root.number("log_sigma");
  f.fit.parameters = int(f.columns.size()) + 1;
  const std::vector<double> cov = root.numbers("covariance");
  const auto n = Eigen::Index(f.fit.parameters);
  if (cov.size() != std::size_t(n * n)) {
    root.fail("covariance", fmt::format("{} entries ({} x {})", n * n, n, n),
              fmt::format("{}", cov.size()));
  }
  f.fit.covariance = Eigen::Map<const Eigen::MatrixXd>(cov.data(), n, n);
  const std::vector<double> energy = root.numbers("energy_density_range_J_cm2");
  if (energy.size() != 2) {
    root.fail("energy_density_range_J_cm2", "[lo, hi]", fmt::format("{} values", energy.size()));
  }
  f.energy_lo_J_cm2 = energy[0];
  f.energy_hi_J_cm2 = energy[1];
  const io::YamlMap ranges = root.map("ranges");
  for (std::size_t j = 1; j < names.size(); ++j) {
    const std::vector<double> r = ranges.numbers(names[j]);
    if (r.size() != 2) {
      ranges.fail(names[j], "[lo, hi]", fmt::format("{} values", r.size()));
    }
    f.ranges.emplace_back(names[j], r[0], r[1]);
  }
  return f;
}

RiskValidation validate_risk(const StudyDefinition& study, const std::vector<Threshold>& thresholds,
                             const RiskFunction& merged) {
  RiskValidation v{};
  v.merged_aic = merged.fit.aic;
  v.merged_log_likelihood = merged.fit.log_likelihood;
  const int n = int(study.configurations.size());
  for (int k = 0; k < n; ++k) {
    // The configuration alone: ln SD and its square only (the source's one curve per
    // configuration, with the mass dependence).
    std::vector<Threshold> own;
    for (const Threshold& t : thresholds) {
      if (t.configuration == k) {
        own.push_back(t);
      }
    }
    v.alone.emplace_back();
    if (own.empty()) {
      continue;
    }
    try {
      const RiskFunction& f = v.alone.back().emplace(fit_risk(study, own));
      v.separate_aic += f.fit.aic;
      v.separate_log_likelihood += f.fit.log_likelihood;
    } catch (const std::invalid_argument&) {
      v.separate_aic = NAN;
    }
    if (n < 2) {
      continue;
    }
    const RiskFunction without = fit_risk(study, thresholds, k);
    LeaveOneOut l;
    l.configuration = study.configurations[std::size_t(k)].name;
    for (const Threshold& t : own) {
      l.mass_g.push_back(t.mass_g);
      const double mid = t.status == ThresholdStatus::found ? 0.5 * (t.lo_m_s + t.hi_m_s) : NAN;
      l.own_m_s.push_back(mid);
      const Impact impact = configuration_impact(study, k, t.mass_g);
      const double v50 = risk_at(without, impact, 10.0).velocity_50_m_s.value;
      l.predicted_m_s.push_back(v50);
      if (std::abs(v50 - mid) <= study.velocity_step_m_s) {
        ++l.within_step;
      }
    }
    v.left_out.push_back(std::move(l));
  }
  return v;
}

} // namespace dermadyn::study
