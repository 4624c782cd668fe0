#include "study/report.hpp"

#include "study/analysis.hpp"
#include "study/results_store.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>

namespace dermadyn::study {
namespace {

/// CSV and markdown numbers: empty for NaN.
std::string num(double v, const char* format = "{:.6g}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : "";
}

/// A CSV text field, quoted when it holds a comma or a quote (RFC 4180).
std::string field(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) {
    return text;
  }
  std::string out = "\"";
  for (const char c : text) {
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return out + '"';
}

std::ofstream open(const std::filesystem::path& p) {
  std::ofstream out(p);
  if (!out) {
    throw std::runtime_error(fmt::format("{}: cannot write", p.string()));
  }
  return out;
}

/// The configuration's threshold velocity at a sectional density, linear in log(sectional
/// density) between the masses that bracket it; NaN outside the study's masses.
double threshold_at(const std::vector<Threshold>& ts, int configuration, double sd) {
  std::vector<std::pair<double, double>> pts;
  for (const Threshold& t : ts) {
    if (t.configuration == configuration && t.status == ThresholdStatus::found) {
      pts.emplace_back(t.sectional_density_g_cm2, t.hi_m_s);
    }
  }
  std::sort(pts.begin(), pts.end());
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    if (sd >= pts[i].first && sd <= pts[i + 1].first) {
      const double s = std::log(sd / pts[i].first) / std::log(pts[i + 1].first / pts[i].first);
      return pts[i].second + s * (pts[i + 1].second - pts[i].second);
    }
  }
  return NAN;
}

constexpr double edge_limit = 1.05;

void write_cases(const std::filesystem::path& dir, const StudyDefinition& s,
                 const std::vector<CaseRow>& rows,
                 const std::map<std::string, StoredCase>& stored) {
  std::ofstream out = open(dir / "cases.csv");
  out << "id,configuration,mass_g,velocity_m_s,sectional_density_g_cm2,energy_density_J_cm2,"
         "momentum_density_Ns_cm2,ok,failed,max_damage,failure_time_ms,max_skin_displacement_mm,"
         "edge_max_stretch,edge_ok,peak_force_N,impactor_rebound_m_s,hourglass_to_internal,"
         "energy_balance_error,end\n";
  std::ofstream timing = open(dir / "timing.csv");
  timing << "id,worker,elements,cycles,wall_s,element_cycles_per_s\n";
  for (const CaseRow& c : rows) {
    const double r = s.configurations[std::size_t(c.configuration)].impactor_radius_mm;
    const CaseResult& x = c.result;
    const std::string id = case_id(s, {c.configuration, c.mass_g, c.velocity_m_s});
    out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", id,
                       s.configurations[std::size_t(c.configuration)].name, c.mass_g,
                       c.velocity_m_s, num(sectional_density_g_cm2(c.mass_g, r)),
                       num(energy_density_J_cm2(c.mass_g, c.velocity_m_s, r)),
                       num(momentum_density_Ns_cm2(c.mass_g, c.velocity_m_s, r)), int(x.ok),
                       int(x.failed), num(x.max_damage), num(x.failure_time_ms),
                       num(x.max_skin_displacement_mm), num(x.edge_max_stretch),
                       int(x.edge_max_stretch < edge_limit), num(x.peak_force_N),
                       num(x.impactor_rebound_m_s), num(x.hourglass_to_internal),
                       num(x.energy_balance_error), x.end);
    timing << fmt::format("{},{},{},{},{:.3f},{:.4g}\n", id, stored.at(id).worker, x.elements,
                          x.cycles, x.wall_s,
                          x.wall_s > 0 ? double(x.elements) * double(x.cycles) / x.wall_s : 0.0);
  }
}

} // namespace

ReportFiles write_report(const std::filesystem::path& dir) {
  const std::filesystem::path db = dir / "results.sqlite";
  if (!std::filesystem::is_regular_file(db)) {
    throw std::runtime_error(fmt::format("{}: no results store (run dermadyn study ... --out {})",
                                         db.string(), dir.string()));
  }
  const ResultsStore store(db);
  const StudyDefinition s = store.study();
  const std::map<std::string, StoredCase> stored = store.cases();
  std::map<std::string, CaseResult> results;
  for (const auto& [id, c] : stored) {
    results.emplace(id, c.result);
  }
  const std::vector<CaseRow> rows = study_rows(s, results);
  const std::vector<Threshold> ts = thresholds(s, rows);
  const std::vector<InjuryResponse> responses = injury_responses(s, rows);
  const auto name = [&](int k) { return s.configurations[std::size_t(k)].name; };
  write_cases(dir, s, rows, stored);

  std::ofstream t = open(dir / "thresholds.csv");
  t << "configuration,mass_g,sectional_density_g_cm2,status,no_failure_m_s,failure_m_s,"
       "energy_density_J_cm2,momentum_density_Ns_cm2,failure_displacement_mm,"
       "damage_initiation_m_s,cases\n";
  for (const Threshold& x : ts) {
    t << fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", name(x.configuration), x.mass_g,
                     num(x.sectional_density_g_cm2), status_key(x.status), num(x.lo_m_s),
                     num(x.hi_m_s), num(x.energy_density_J_cm2), num(x.momentum_density_Ns_cm2),
                     num(x.failure_displacement_mm), num(x.initiation_m_s), x.cases);
  }
  std::ofstream ir = open(dir / "injury_response.csv");
  ir << "configuration,scale_J_cm2,shape,rmse,r2,points,note\n";
  std::ofstream rp = open(dir / "response_points.csv");
  rp << "configuration,energy_density_J_cm2,normalised_damage\n";
  for (const InjuryResponse& r : responses) {
    ir << fmt::format("{},{},{},{},{},{},{}\n", name(r.configuration),
                      r.fit ? num(r.fit->scale) : "", r.fit ? num(r.fit->shape) : "",
                      r.fit ? num(r.fit->rmse) : "", r.fit ? num(r.fit->r2) : "", r.points.size(),
                      r.note);
    for (const ResponsePoint& p : r.points) {
      rp << fmt::format("{},{},{}\n", name(r.configuration), num(p.energy_density_J_cm2),
                        num(p.normalised_damage));
    }
  }
  std::ofstream mu = open(dir / "munitions.csv");
  mu << "name,radius_mm,mass_g,velocity_m_s,sectional_density_g_cm2,energy_density_J_cm2,"
        "momentum_density_Ns_cm2";
  for (const Configuration& c : s.configurations) {
    mu << fmt::format(",threshold_m_s_{}", c.name);
  }
  mu << '\n';
  for (const Munition& m : less_lethal_munitions()) {
    const double sd = sectional_density_g_cm2(m.mass_g, m.radius_mm);
    mu << fmt::format("{},{},{},{},{},{},{}", field(m.name), m.radius_mm, m.mass_g, m.velocity_m_s,
                      num(sd), num(energy_density_J_cm2(m.mass_g, m.velocity_m_s, m.radius_mm)),
                      num(momentum_density_Ns_cm2(m.mass_g, m.velocity_m_s, m.radius_mm)));
    for (int k = 0; k < int(s.configurations.size()); ++k) {
      mu << ',' << num(threshold_at(ts, k, sd), "{:.4g}");
    }
    mu << '\n';
  }
  std::ofstream lit = open(dir / "literature.csv");
  lit << "source,what,energy_density_lo_J_cm2,energy_density_hi_J_cm2,sectional_density_g_cm2,"
         "velocity_m_s\n";
  for (const LiteratureThreshold& l : literature_thresholds()) {
    lit << fmt::format("{},{},{},{},{},{}\n", field(l.source), field(l.what),
                       num(l.energy_density_lo_J_cm2), num(l.energy_density_hi_J_cm2),
                       num(l.sectional_density_g_cm2), num(l.velocity_m_s));
  }

  // report.md
  int found = 0;
  int failures = 0;
  int errors = 0;
  int edge_over = 0;
  double wall = 0.0;
  for (const CaseRow& c : rows) {
    failures += c.result.ok && c.result.failed;
    errors += !c.result.ok;
    edge_over += c.result.ok && !(c.result.edge_max_stretch < edge_limit);
    wall += c.result.wall_s;
  }
  std::ofstream md = open(dir / "report.md");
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
  md << "## Failure thresholds\n\nThe threshold is the lowest velocity that opened the skin; the "
        "bracket's lower end is the highest velocity below it that did not. Densities use the "
        "presented area pi r^2.\n\n";
  md << "| configuration | mass (g) | sectional density (g/cm^2) | bracket (m/s) | threshold "
        "(m/s) | energy density (J/cm^2) | momentum density (N s/cm^2) | failure displacement "
        "(mm) | damage from (m/s) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Threshold& x : ts) {
    found += x.status == ThresholdStatus::found;
    const std::string bracket = x.status == ThresholdStatus::found
                                    ? fmt::format("{} - {}", x.lo_m_s, x.hi_m_s)
                                    : (x.status == ThresholdStatus::above_max
                                           ? fmt::format("no failure up to {}", num(x.lo_m_s))
                                           : std::string(status_key(x.status)));
    md << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", name(x.configuration),
                      x.mass_g, num(x.sectional_density_g_cm2, "{:.3g}"), bracket,
                      num(x.hi_m_s, "{:.4g}"), num(x.energy_density_J_cm2, "{:.3g}"),
                      num(x.momentum_density_Ns_cm2, "{:.3g}"),
                      num(x.failure_displacement_mm, "{:.3g}"), num(x.initiation_m_s, "{:.4g}"));
  }
  md << "\n![Thresholds against sectional density](thresholds.png)\n\n";
  if (s.mode == Mode::matrix) {
    md << "## Damage map\n\nContours of max skin damage over velocity and sectional density, "
          "with the less-lethal munitions of table 13.\n\n![Damage map](damage_map.png)\n\n"
          "Velocity of damage initiation (D > 0) to failure per sectional density, and the same "
          "normalised to each curve's maximum:\n\n![Floating bars](floating_bars.png)\n\n";
  }
  md << "## Failure displacement\n\n![Failure displacement](failure_displacement.png)\n\n";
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
      const double v = threshold_at(ts, k, sd);
      md << fmt::format(" {}{} |", num(v, "{:.4g}"), v < m.velocity_m_s ? " *" : "");
    }
    md << '\n';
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
  return {int(rows.size()), found, dir / "report.md"};
}

} // namespace dermadyn::study
