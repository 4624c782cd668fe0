#include "study/report_tables.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dermadyn::study::report_detail {
namespace {

/// The study, its counts and its configurations.
void header(std::ostream& md, const StudyAnalysis& a) {
  const StudyDefinition& s = a.study;
  const std::vector<CaseRow>& rows = a.rows;
  int failures = 0;
  int errors = 0;
  double wall = 0.0;
  for (const CaseRow& c : rows) {
    failures += c.result.ok && c.result.failed;
    errors += !c.result.ok;
    wall += c.result.wall_s;
  }
  md << "# Impact study report\n\n";
  md << fmt::format("Study `{}`, {} mode: {} configurations x {} masses, velocities {} to {} "
                    "m/s{}.\n\n",
                    s.source, s.mode == Mode::matrix ? "matrix" : "threshold",
                    s.configurations.size(), s.masses_g.size(), s.velocity_min_m_s,
                    s.velocity_max_m_s,
                    s.mode == Mode::matrix ? fmt::format(" in steps of {}", s.velocity_step_m_s)
                                           : fmt::format(", bisection to {} m/s", s.tolerance_m_s));
  md << fmt::format("{} cases: {} with open skin injury (first erosion), {} stopped on a "
                    "numerical failure; {} core-hours of simulation ({:.0f} s).\n\n",
                    rows.size(), failures, errors, num(wall / 3600.0, "{:.3g}"), wall);
  md << "| configuration | sam-impact keys |\n|---|---|\n";
  for (const Configuration& c : s.configurations) {
    std::vector<std::string> kv;
    for (const auto& [k, v] : c.case_keys) {
      kv.push_back(fmt::format("{}={}", k, v));
    }
    md << fmt::format("| {} | {} |\n", c.name, fmt::join(kv, ", "));
  }
  std::vector<std::string> common;
  for (const auto& [k, v] : s.case_keys) {
    common.push_back(fmt::format("{}={}", k, v));
  }
  md << fmt::format("\nEvery configuration: {}.\n\n", fmt::join(common, ", "));
}

/// Thresholds per configuration and mass; the damage map and floating bars of a matrix.
void threshold_section(std::ostream& md, const StudyAnalysis& a) {
  const StudyDefinition& s = a.study;
  const std::vector<Threshold>& ts = a.thresholds;
  const auto name = [&](int k) { return a.name(k); };
  md << "## Failure thresholds\n\nThe threshold is the lowest velocity that opened the skin; the "
        "bracket's lower end is the highest velocity below it that did not. Densities use the "
        "presented area pi r^2.\n\n";
  md << "| configuration | mass (g) | sectional density (g/cm^2) | bracket (m/s) | threshold "
        "(m/s) | energy density (J/cm^2) | momentum density (N s/cm^2) | failure displacement "
        "(mm) | damage from (m/s) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Threshold& x : ts) {
    const std::string bracket = x.status == ThresholdStatus::found
                                    ? fmt::format("{} - {}", x.lo_m_s, x.hi_m_s)
                                    : (x.status == ThresholdStatus::above_max
                                           ? fmt::format("no failure up to {}", num(x.lo_m_s))
                                           : std::string(status_key(x.status)));
    md << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", name(x.configuration),
                      x.mass_g, num(x.sectional_density_g_cm2, "{:.3g}"), bracket,
                      num(x.hi_m_s, "{:.4g}"), num(x.energy_density_J_cm2, "{:.3g}"),
                      num(x.momentum_density_Ns_cm2, "{:.3g}"),
                      num(x.failure_displacement_mm, "{:.3g}"),
                      s.mode == Mode::matrix ? num(x.initiation_m_s, "{:.4g}") : "-");
  }
  if (s.mode == Mode::threshold) {
    md << "\nIn threshold mode the cases lie where the bisection put them, so the velocity of "
          "damage initiation, the damage map, the floating bars and the injury-response fit "
          "are not drawn from them: run the study in matrix mode for those.\n";
  }
  md << "\n![Thresholds against sectional density](thresholds.png)\n\n";
  if (s.mode == Mode::matrix) {
    md << "## Damage map\n\nContours of max skin damage over velocity and sectional density, "
          "with the less-lethal munitions of table 13.\n\n![Damage map](damage_map.png)\n\n"
          "Velocity of damage initiation (D > 0) to failure per sectional density, and the same "
          "normalised to each curve's maximum:\n\n![Floating bars](floating_bars.png)\n\n";
  }
  md << "## Failure displacement\n\n![Failure displacement](failure_displacement.png)\n\n";
}

/// The Weibull fits.
void response_section(std::ostream& md, const StudyAnalysis& a) {
  const std::vector<InjuryResponse>& responses = a.responses;
  const auto name = [&](int k) { return a.name(k); };
  md << "## Injury response\n\nWeibull CDF P = 1 - exp(-(E/lambda)^k) of normalised damage (1 at "
        "failure, else max damage over the configuration's largest) against impactor energy "
        "density E.\n\n| configuration | lambda (J/cm^2) | k | RMSE | R^2 | points |\n"
        "|---|---|---|---|---|---|\n";
  for (const InjuryResponse& r : responses) {
    md << fmt::format(
        "| {} | {} | {} | {} | {} | {}{} |\n", name(r.configuration),
        r.fit ? num(r.fit->scale, "{:.4g}") : "-", r.fit ? num(r.fit->shape, "{:.4g}") : "-",
        r.fit ? num(r.fit->rmse, "{:.3g}") : "-", r.fit ? num(r.fit->r2, "{:.4f}") : "-",
        r.points.size(), r.note.empty() ? "" : " (" + r.note + ")");
  }
  md << "\n![Injury response](injury_response.png)\n\n";
}

/// Table 13 against each configuration's threshold.
void munition_section(std::ostream& md, const StudyAnalysis& a) {
  const StudyDefinition& s = a.study;
  const std::vector<Threshold>& ts = a.thresholds;
  md << "## Less-lethal munitions (table 13)\n\nEach configuration's threshold velocity at the "
        "munition's sectional density (linear in log sectional density between the study's "
        "masses; blank outside them); * marks a munition faster than the threshold.\n\n";
  md << "| munition | mass (g) | radius (mm) | velocity (m/s) | sectional density (g/cm^2) | "
        "energy density (J/cm^2) |";
  for (const Configuration& c : s.configurations) {
    md << fmt::format(" {} (m/s) |", c.name);
  }
  md << "\n|---|---|---|---|---|---|";
  for (std::size_t k = 0; k < s.configurations.size(); ++k) {
    md << "---|";
  }
  md << '\n';
  for (const Munition& m : less_lethal_munitions()) {
    const double sd = sectional_density_g_cm2(m.mass_g, m.radius_mm);
    md << fmt::format("| {} | {} | {} | {} | {:.3g} | {:.3g} |", m.name, m.mass_g, m.radius_mm,
                      m.velocity_m_s, sd,
                      energy_density_J_cm2(m.mass_g, m.velocity_m_s, m.radius_mm));
    for (int k = 0; k < int(s.configurations.size()); ++k) {
      const double v = threshold_velocity_at(ts, k, sd);
      md << fmt::format(" {}{} |", num(v, "{:.4g}"), v < m.velocity_m_s ? " *" : "");
    }
    md << '\n';
  }
}

/// The cases whose skin edge stretch reached the limit.
void edge_section(std::ostream& md, const StudyAnalysis& a) {
  const StudyDefinition& s = a.study;
  const std::vector<CaseRow>& rows = a.rows;
  int errors = 0;
  int edge_over = 0;
  for (const CaseRow& c : rows) {
    errors += !c.result.ok;
    edge_over += c.result.ok && !(c.result.edge_max_stretch < edge_limit);
  }
  md << "\n## Edge-stretch check\n\n";
  md << fmt::format("Skin stretch at the model edge below {} in {} of {} cases.", edge_limit,
                    int(rows.size()) - edge_over - errors, int(rows.size()) - errors);
  if (edge_over > 0) {
    md << " Over the limit (the model edge takes part; a larger model_radius_mm is needed):\n\n";
    md << "| case | edge stretch |\n|---|---|\n";
    for (const CaseRow& c : rows) {
      if (c.result.ok && !(c.result.edge_max_stretch < edge_limit)) {
        md << fmt::format("| {} | {:.4f} |\n",
                          case_id(s, {c.configuration, c.mass_g, c.velocity_m_s}),
                          c.result.edge_max_stretch);
      }
    }
  }
  md << "\nEvery case with its edge stretch: cases.csv (edge_ok).\n";
}

/// Hourglass and energy-balance figures per configuration.
void quality_section(std::ostream& md, const StudyAnalysis& a) {
  const StudyDefinition& s = a.study;
  const std::vector<CaseRow>& rows = a.rows;
  const auto name = [&](int k) { return a.name(k); };
  md << "\n## Numerical quality\n\nHourglass energy over internal energy (before any erosion; "
        "the usual limit is 0.1) and the largest energy-balance error, per configuration.\n\n"
        "| configuration | hourglass/internal median | max | cases over 0.1 | balance error max "
        "|\n|---|---|---|---|---|\n";
  for (int k = 0; k < int(s.configurations.size()); ++k) {
    std::vector<double> hg;
    double balance = 0.0;
    for (const CaseRow& c : rows) {
      if (c.configuration == k && c.result.ok && std::isfinite(c.result.hourglass_to_internal)) {
        hg.push_back(c.result.hourglass_to_internal);
        balance = std::max(balance, c.result.energy_balance_error);
      }
    }
    if (hg.empty()) {
      continue;
    }
    std::sort(hg.begin(), hg.end());
    md << fmt::format(
        "| {} | {:.3f} | {:.3f} | {} of {} | {:.2g} |\n", name(k), hg[hg.size() / 2], hg.back(),
        std::count_if(hg.begin(), hg.end(), [](double h) { return h > 0.1; }), hg.size(), balance);
  }
}

} // namespace

void write_markdown(const std::filesystem::path& dir, const StudyAnalysis& a) {
  io::OutputFile md = open(dir / "report.md");
  header(md, a);
  threshold_section(md, a);
  response_section(md, a);
  munition_section(md, a);
  edge_section(md, a);
  quality_section(md, a);
  md.commit();
}

} // namespace dermadyn::study::report_detail
