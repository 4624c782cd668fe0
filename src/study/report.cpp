#include "study/report.hpp"

#include "study/report_tables.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace dermadyn::study {
namespace report_detail {

/// CSV and markdown numbers: empty for NaN.
std::string num(double v, const char* format) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : "";
}

io::OutputFile open(const std::filesystem::path& p) {
  return io::OutputFile(p);
}

} // namespace report_detail

namespace {

using namespace report_detail;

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

/// cases.csv (no timing: two runs of a study compare equal) and timing.csv.
void write_cases(const std::filesystem::path& dir, const StudyAnalysis& a) {
  const StudyDefinition& s = a.study;
  const std::vector<CaseRow>& rows = a.rows;
  io::OutputFile out = open(dir / "cases.csv");
  out << "id,configuration,mass_g,velocity_m_s,sectional_density_g_cm2,energy_density_J_cm2,"
         "momentum_density_Ns_cm2,ok,failed,max_damage,failure_time_ms,max_skin_displacement_mm,"
         "edge_max_stretch,edge_ok,peak_force_N,impactor_rebound_m_s,hourglass_to_internal,"
         "energy_balance_error,end\n";
  io::OutputFile timing = open(dir / "timing.csv");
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
    timing << fmt::format("{},{},{},{},{:.3f},{:.4g}\n", id, a.stored.at(id).worker, x.elements,
                          x.cycles, x.wall_s,
                          x.wall_s > 0 ? double(x.elements) * double(x.cycles) / x.wall_s : 0.0);
  }
  out.commit();
  timing.commit();
}

void write_thresholds(const std::filesystem::path& dir, const StudyAnalysis& a) {
  const std::vector<Threshold>& ts = a.thresholds;
  const auto name = [&](int k) { return a.name(k); };
  io::OutputFile t = open(dir / "thresholds.csv");
  t << "configuration,mass_g,sectional_density_g_cm2,status,no_failure_m_s,failure_m_s,"
       "energy_density_J_cm2,momentum_density_Ns_cm2,failure_displacement_mm,"
       "damage_initiation_m_s,cases\n";
  for (const Threshold& x : ts) {
    t << fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", name(x.configuration), x.mass_g,
                     num(x.sectional_density_g_cm2), status_key(x.status), num(x.lo_m_s),
                     num(x.hi_m_s), num(x.energy_density_J_cm2), num(x.momentum_density_Ns_cm2),
                     num(x.failure_displacement_mm),
                     a.study.mode == Mode::matrix ? num(x.initiation_m_s) : std::string(), x.cases);
  }
  t.commit();
}

/// injury_response.csv and the points it was fitted to (response_points.csv).
void write_responses(const std::filesystem::path& dir, const StudyAnalysis& a) {
  const std::vector<InjuryResponse>& responses = a.responses;
  const auto name = [&](int k) { return a.name(k); };
  io::OutputFile ir = open(dir / "injury_response.csv");
  ir << "configuration,scale_J_cm2,shape,rmse,r2,points,note\n";
  io::OutputFile rp = open(dir / "response_points.csv");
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
  ir.commit();
  rp.commit();
}

/// munitions.csv (with each configuration's threshold at the munition) and literature.csv.
void write_references(const std::filesystem::path& dir, const StudyAnalysis& a) {
  const StudyDefinition& s = a.study;
  const std::vector<Threshold>& ts = a.thresholds;
  io::OutputFile mu = open(dir / "munitions.csv");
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
      mu << ',' << num(threshold_velocity_at(ts, k, sd), "{:.4g}");
    }
    mu << '\n';
  }
  io::OutputFile lit = open(dir / "literature.csv");
  lit << "source,what,energy_density_lo_J_cm2,energy_density_hi_J_cm2,sectional_density_g_cm2,"
         "velocity_m_s,projectile_sectional_density_g_cm2\n";
  for (const LiteratureThreshold& l : literature_thresholds()) {
    lit << fmt::format("{},{},{},{},{},{},{}\n", field(l.source), field(l.what),
                       num(l.energy_density_lo_J_cm2), num(l.energy_density_hi_J_cm2),
                       num(l.sectional_density_g_cm2), num(l.velocity_m_s),
                       num(l.projectile_sectional_density_g_cm2));
  }
  mu.commit();
  lit.commit();
}

} // namespace

ReportFiles write_report(const std::filesystem::path& dir) {
  const std::filesystem::path db = dir / "results.sqlite";
  if (!std::filesystem::is_regular_file(db)) {
    throw std::runtime_error(fmt::format("{}: no results store (run dermadyn study ... --out {})",
                                         db.string(), dir.string()));
  }
  const ResultsStore store(db);
  StudyAnalysis a{store.study(), store.cases(), {}, {}, {}};
  std::map<std::string, CaseResult> results;
  for (const auto& [id, c] : a.stored) {
    results.emplace(id, c.result);
  }
  a.rows = study_rows(a.study, results);
  a.thresholds = thresholds(a.study, a.rows);
  a.responses = injury_responses(a.study, a.rows);
  if (a.study.mode == Mode::threshold) {
    // A threshold search's cases sit where its bisection put them, crowded about each
    // threshold: no sample of the energy range for a response curve (issue 29).
    for (InjuryResponse& r : a.responses) {
      r.fit.reset();
      r.note = "threshold mode: the cases are bisection points, not a sample of the energies; "
               "fit a matrix study";
    }
  }
  write_cases(dir, a);
  write_thresholds(dir, a);
  write_responses(dir, a);
  write_references(dir, a);
  write_markdown(dir, a);
  write_risk(dir, a);
  // What the plots need to know of the study.
  io::write_file(dir / "study.json",
                 nlohmann::json{{"source", a.study.source},
                                {"mode", a.study.mode == Mode::matrix ? "matrix" : "threshold"}}
                         .dump(2) +
                     "\n");
  const auto count = [&](ThresholdStatus status) {
    return int(std::count_if(a.thresholds.begin(), a.thresholds.end(),
                             [&](const Threshold& t) { return t.status == status; }));
  };
  return {int(a.rows.size()), count(ThresholdStatus::found), count(ThresholdStatus::below_min),
          count(ThresholdStatus::above_max), dir / "report.md"};
}

} // namespace dermadyn::study
