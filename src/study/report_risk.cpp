// The merged risk function's part of a study report: risk.yaml (the function, for `dermadyn
// risk`), risk.md (its parameters, the leave-one-configuration-out check, the likelihood
// against separate fits, the model risk at the literature points and at the munitions of
// table 13) and risk_curves.csv (for the plot).

#include "study/report_tables.hpp"
#include "study/risk.hpp"

#include <cmath>
#include <fmt/format.h>

namespace dermadyn::study::report_detail {
namespace {

std::string estimate(const Estimate& e, const char* format) {
  return fmt::format("{} ({}-{})", num(e.value, format), num(e.lo, format), num(e.hi, format));
}

void parameters(std::ostream& md, const RiskFunction& f) {
  md << "| covariate | coefficient | 95 % interval |\n|---|---|---|\n";
  const auto n = f.columns.size();
  for (std::size_t j = 0; j <= n; ++j) {
    const double b = j < n ? f.fit.beta[j] : f.fit.log_sigma;
    const double sd = std::sqrt(f.fit.covariance(Eigen::Index(j), Eigen::Index(j)));
    md << fmt::format("| {} | {} | {} to {} |\n", j < n ? f.columns[j] : "ln sigma",
                      num(b, "{:.4g}"), num(b - 1.96 * sd, "{:.4g}"), num(b + 1.96 * sd, "{:.4g}"));
  }
  md << fmt::format("\nWeibull shape k = 1 / sigma = {:.3g}; {} thresholds of {} configurations; "
                    "log-likelihood {:.4g}, AIC {:.4g}.\n\n",
                    std::exp(-f.fit.log_sigma), f.fit.observations, f.configurations,
                    f.fit.log_likelihood, f.fit.aic);
}

void leave_one_out(std::ostream& md, const StudyAnalysis& a, const RiskValidation& v) {
  md << fmt::format("## Leave one configuration out\n\nEach configuration's 50 % risk "
                    "velocities predicted by the function fitted to the others, against its own "
                    "thresholds (the bracket's midpoint); within the velocity step ({:g} m/s) "
                    "counts.\n\n",
                    a.study.velocity_step_m_s);
  md << "| configuration | mass (g) | own (m/s) | predicted (m/s) |\n|---|---|---|---|\n";
  int passing = 0;
  for (const LeaveOneOut& l : v.left_out) {
    for (std::size_t i = 0; i < l.mass_g.size(); ++i) {
      md << fmt::format("| {} | {:g} | {} | {} |\n", l.configuration, l.mass_g[i],
                        num(l.own_m_s[i], "{:.1f}"), num(l.predicted_m_s[i], "{:.1f}"));
    }
    passing += l.within_step == int(l.mass_g.size()) ? 1 : 0;
  }
  md << "\n| configuration | within the step |\n|---|---|\n";
  for (const LeaveOneOut& l : v.left_out) {
    md << fmt::format("| {} | {} of {} |\n", l.configuration, l.within_step, l.mass_g.size());
  }
  md << fmt::format("\n{} of {} configurations have every threshold within the step. Merged "
                    "function: log-likelihood {:.4g}, AIC {:.4g}; the configurations fitted "
                    "one by one (ln SD, ln SD^2, sigma each): log-likelihood {:.4g}, AIC "
                    "{:.4g}.\n\n",
                    passing, v.left_out.size(), v.merged_log_likelihood, v.merged_aic,
                    v.separate_log_likelihood, v.separate_aic);
}

/// One literature point: a projectile of sectional density `sd` at energy density `e`.
struct Point {
  std::string source;
  std::string what;
  double sd;
  double e;
};

std::vector<Point> literature_points() {
  std::vector<Point> out;
  for (const LiteratureThreshold& l : literature_thresholds()) {
    const double sd = std::isfinite(l.sectional_density_g_cm2)
                          ? l.sectional_density_g_cm2
                          : l.projectile_sectional_density_g_cm2;
    if (!std::isfinite(sd) || !std::isfinite(l.energy_density_lo_J_cm2)) {
      continue; // no projectile or no energy (Jussila et al.'s velocity alone)
    }
    out.push_back({l.source, l.what, sd, l.energy_density_lo_J_cm2});
    if (l.energy_density_hi_J_cm2 > l.energy_density_lo_J_cm2) {
      out.push_back({l.source, l.what + " (upper end)", sd, l.energy_density_hi_J_cm2});
    }
  }
  return out;
}

/// A sphere of radius `radius_mm` and mass `mass_g` on configuration k's region and skin.
Impact sphere_on(const StudyAnalysis& a, int k, double mass_g, double radius_mm) {
  Impact i = configuration_impact(a.study, k, mass_g);
  i.radius_mm = radius_mm;
  i.cylinder = false;
  return i;
}

void literature(std::ostream& md, const StudyAnalysis& a, const RiskFunction& f) {
  const int n = int(a.study.configurations.size());
  std::string configs;
  std::string rules;
  for (int k = 0; k < n; ++k) {
    configs += " " + a.name(k) + " |";
    rules += "---|";
  }
  md << "## Model risk at the literature points\n\nP(open skin injury) of the merged function "
        "(95 % interval) for a sphere of the literature projectile's sectional density (and the "
        "configuration's impactor radius) on each configuration's region and skin; * marks an "
        "answer outside what the study "
        "covered (`dermadyn risk` says which).\n\n"
     << "| source | point | sectional density (g/cm^2) | energy density (J/cm^2) |" << configs
     << "\n|---|---|---|---|" << rules << "\n";
  for (const Point& p : literature_points()) {
    md << fmt::format("| {} | {} | {:.3g} | {:.3g} |", p.source, p.what, p.sd, p.e);
    for (int k = 0; k < n; ++k) {
      // The study's impactor size at the point's sectional density.
      const double r = a.study.configurations[std::size_t(k)].impactor_radius_mm;
      const double m = p.sd * presented_area_cm2(r);
      const double v = std::sqrt(p.e / energy_density_J_cm2(m, 1.0, r));
      const RiskAnswer x = risk_at(f, sphere_on(a, k, m, r), v);
      md << fmt::format(" {}{} |", estimate(x.probability, "{:.2f}"),
                        x.warnings.empty() ? "" : "*");
    }
    md << "\n";
  }
  md << "\n## Less-lethal munitions (table 13)\n\nP(open skin injury) at the munition's velocity "
        "and, in brackets, its 50 % risk velocity (m/s), on each configuration's region and "
        "skin (a sphere of the munition's mass and radius).\n\n"
     << "| munition | mass (g) | radius (mm) | velocity (m/s) |" << configs << "\n|---|---|---|---|"
     << rules << "\n";
  for (const Munition& mu : less_lethal_munitions()) {
    md << fmt::format("| {} | {:g} | {:g} | {:g} |", mu.name, mu.mass_g, mu.radius_mm,
                      mu.velocity_m_s);
    for (int k = 0; k < n; ++k) {
      const RiskAnswer x = risk_at(f, sphere_on(a, k, mu.mass_g, mu.radius_mm), mu.velocity_m_s);
      md << fmt::format(" {:.2f} ({:.0f}){} |", x.probability.value, x.velocity_50_m_s.value,
                        x.warnings.empty() ? "" : "*");
    }
    md << "\n";
  }
  md << "\n";
}

/// risk_curves.csv: per configuration, over its sectional densities, the energy densities of
/// 10, 50 (with its interval) and 90 % risk of the merged function, and the 50 % of the
/// configuration's own fit (for scripts/plot_study.py's risk.png).
void curves(const std::filesystem::path& dir, const StudyAnalysis& a, const RiskFunction& f,
            const RiskValidation& validation) {
  io::OutputFile out = open(dir / "risk_curves.csv");
  out << "configuration,sectional_density_g_cm2,e10_J_cm2,e50_J_cm2,e50_lo_J_cm2,e50_hi_J_cm2,"
         "e90_J_cm2,e50_alone_J_cm2\n";
  for (int k = 0; k < int(a.study.configurations.size()); ++k) {
    const std::optional<RiskFunction>& alone = validation.alone[std::size_t(k)];
    const double r = a.study.configurations[std::size_t(k)].impactor_radius_mm;
    const auto [lo, hi] = std::minmax_element(a.study.masses_g.begin(), a.study.masses_g.end());
    for (int i = 0; i <= 40; ++i) {
      const double m = *lo * std::pow(*hi / *lo, i / 40.0);
      const Impact impact = configuration_impact(a.study, k, m);
      const RiskAnswer x = risk_at(f, impact, 10.0);
      const auto e = [&](double v) { return energy_density_J_cm2(m, v, r); };
      const double own_e50 = alone ? e(risk_at(*alone, impact, 10.0).velocity_50_m_s.value) : NAN;
      out << fmt::format("{},{},{},{},{},{},{},{}\n", a.name(k), num(sectional_density_g_cm2(m, r)),
                         num(e(x.velocity_10_m_s.value)), num(e(x.velocity_50_m_s.value)),
                         num(e(x.velocity_50_m_s.lo)), num(e(x.velocity_50_m_s.hi)),
                         num(e(x.velocity_90_m_s.value)), num(own_e50));
    }
  }
  out.commit();
}

} // namespace

void write_risk(const std::filesystem::path& dir, const StudyAnalysis& a) {
  io::OutputFile md = open(dir / "risk.md");
  md << "# Merged skin injury risk function\n\n"
        "A Weibull accelerated-failure-time model of the threshold energy density over every "
        "configuration and mass (study/risk.hpp): P(open skin injury) = 1 - exp(-(e / "
        "lambda)^k), ln lambda = x . beta. Query it with `dermadyn risk --function risk.yaml`.\n\n";
  RiskFunction f;
  try {
    f = fit_risk(a.study, a.thresholds);
  } catch (const std::invalid_argument& e) {
    md << "No function: " << e.what() << "\n";
    md.commit();
    return;
  }
  f.provenance = fmt::format("{} (dermadyn report {})", f.provenance, dir.string());
  io::write_file(dir / "risk.yaml", risk_yaml(f));
  parameters(md, f);
  const RiskValidation validation = validate_risk(a.study, a.thresholds, f);
  leave_one_out(md, a, validation);
  literature(md, a, f);
  curves(dir, a, f, validation);
  md << "![Merged risk function](risk.png)\n";
  md.commit();
}

} // namespace dermadyn::study::report_detail
