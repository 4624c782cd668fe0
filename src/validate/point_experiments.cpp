#include "validate/point_experiments.hpp"

#include "data/nrmse.hpp"
#include "io/table_csv.hpp"
#include "point/driver.hpp"
#include "validate/reference.hpp"

#include <cmath>
#include <fmt/format.h>

namespace dermadyn::validate {
namespace {

std::string mean_sd(const MeanSd& m) {
  return fmt::format("{:.4g} ± {:.3g} (n = {})", m.mean, m.sd, m.n);
}

Row failed_row(const std::string& label, const std::string& experiment, const std::string& quantity,
               const std::string& message) {
  Row r;
  r.material = label;
  r.experiment = experiment;
  r.quantity = quantity;
  r.verdict = Verdict::run_failed;
  r.note = message;
  return r;
}

void write_curve(const std::filesystem::path& path, const point::PointRun& run) {
  std::vector<std::vector<double>> cols(5);
  for (const point::PointRow& r : run.rows) {
    cols[0].push_back(r.time_ms);
    cols[1].push_back(r.stretch);
    cols[2].push_back(r.true_stress_MPa);
    cols[3].push_back(r.eng_stress_MPa);
    cols[4].push_back(r.damage);
  }
  io::write_table(path, {"time_ms", "stretch", "true_stress_MPa", "eng_stress_MPa", "damage"},
                  cols);
}

/// N-RMSE of the driver's true stress against the source's curve, over the stretches both reach.
double nrmse_to_source(const material::QlvOgdenDamage& law, double rate,
                       const point::PointRun& run) {
  data::XyCurve reference;
  for (const auto& [stretch, stress] : source_tension_curve(law.parameters(), rate)) {
    reference.x.push_back(stretch);
    reference.y.push_back(stress);
  }
  data::XyCurve model;
  for (const point::PointRow& r : run.rows) {
    if (model.x.empty() || r.stretch > model.x.back()) {
      model.x.push_back(r.stretch);
      model.y.push_back(r.true_stress_MPa);
    }
  }
  return data::nrmse(reference, model);
}

} // namespace

std::vector<std::pair<double, double>>
source_tension_curve(const material::QlvOgdenDamageParameters& p, double rate_per_s, int steps) {
  const double lam_f = std::isfinite(p.damage.failure_stretch) ? p.damage.failure_stretch : 2.0;
  const double rate_per_ms = rate_per_s * 1.0e-3;
  const double dt = (lam_f - 1.0) / rate_per_ms / steps;
  double g_inf = 1.0;
  for (const material::PronyTerm& t : p.prony.terms) {
    g_inf -= t.g;
  }
  const auto elastic = [&](double lam) {
    double s = 0.0;
    for (const material::OgdenTerm& t : p.ogden.terms) {
      s += t.mu_MPa * (std::pow(lam, t.alpha) - std::pow(lam, -0.5 * t.alpha));
    }
    return s;
  };
  const auto damage = [&](double lam) {
    const double x = lam - p.damage.initiation_stretch;
    return (!p.switches.damage || x <= 0.0) ? 0.0 : p.damage.d1 * x + p.damage.d2 * x * x;
  };
  std::vector<double> h(p.prony.terms.size(), 0.0);
  std::vector<std::pair<double, double>> curve{{1.0, 0.0}};
  double se_old = 0.0;
  for (int n = 1; n <= steps; ++n) {
    const double lam = 1.0 + rate_per_ms * dt * n;
    const double se = elastic(lam);
    double s = g_inf * se;
    for (std::size_t i = 0; i < h.size(); ++i) {
      // h_i' = -beta_i h_i + d(sigma_e)/dt with sigma_e linear over the step: exact update.
      const double bdt = p.prony.terms[i].beta_per_ms * dt;
      const double decay = std::exp(-bdt);
      const double weight = bdt > 1e-12 ? -std::expm1(-bdt) / bdt : 1.0;
      h[i] = decay * h[i] + weight * (se - se_old);
      s += p.prony.terms[i].g * h[i];
    }
    se_old = se;
    curve.emplace_back(lam, (p.switches.viscoelastic ? s : se) * (1.0 - damage(lam)));
  }
  return curve;
}

std::vector<Row> tension_rows(const material::Material& m, const std::string& label,
                              const std::filesystem::path& dir) {
  std::vector<Row> rows;
  for (const double rate : {1.0, 75.0, 180.0}) {
    const std::string experiment = fmt::format("dynamic tension {:g} /s", rate);
    point::PathOptions o;
    o.kind = point::PathKind::uniaxial;
    o.rate_per_s = rate;
    o.stretches = {2.5};
    o.steps = 3000;
    const point::PointRun run = point::run(m, o);
    write_curve(dir / fmt::format("tension_{:g}_per_s.csv", rate), run);
    if (!run.error.empty()) {
      rows.push_back(failed_row(label, experiment, "all", run.error));
      continue;
    }
    for (const TensionGroup& g : tension_groups()) {
      if (g.rate_per_s != rate) {
        continue;
      }
      const std::string e = fmt::format("{}, {}", experiment, g.orientation);
      const auto add = [&](const char* quantity, const MeanSd& ref, double value) {
        Row r;
        r.material = label;
        r.experiment = e;
        r.quantity = quantity;
        r.experiment_mean = ref.mean;
        r.experiment_sd = ref.sd;
        r.experiment_text = fmt::format("table 4: {}", mean_sd(ref));
        r.value = value;
        rows.push_back(banded(std::move(r)));
      };
      add("eng_UTS_MPa", g.uts_MPa, run.summary.uts_eng_MPa);
      add("stretch_at_UTS", g.stretch_at_uts, run.summary.stretch_at_uts);
      add("failure_stretch", g.failure_stretch, run.summary.failure_stretch.value_or(NAN));
    }
    const auto* skin = std::get_if<material::QlvOgdenDamage>(&m);
    Row r;
    r.material = label;
    r.experiment = experiment;
    r.quantity = "true-stress N-RMSE vs the source's fitted curve";
    r.experiment_text = "table-9 law, 1-D incompressible";
    const double source = source_tension_nrmse(rate);
    r.source_model =
        source >= 0.0 ? fmt::format("its N-RMSE vs experiment {:.2f} %", 100 * source) : "-";
    if (skin == nullptr) {
      r.note = "not a qlv-ogden-damage set";
    } else {
      try {
        r.value = nrmse_to_source(*skin, rate, run);
        r.note = fmt::format("{:.2f} %", 100.0 * r.value);
      } catch (const std::exception& e) {
        r.note = e.what();
      }
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<Row> relaxation_rows(const material::Material& m, const std::string& label,
                                 const std::filesystem::path& dir) {
  const RelaxationReference ref;
  const std::string experiment = "stress relaxation, 4 step-holds at 2 /s, 60 s";
  point::PathOptions o;
  o.kind = point::PathKind::relaxation;
  o.rate_per_s = ref.rate_per_s;
  o.stretches = ref.stretches;
  o.hold_ms = ref.hold_ms;
  o.steps = 400;
  const point::PointRun run = point::run(m, o);
  write_curve(dir / "relaxation.csv", run);
  if (!run.error.empty()) {
    return {failed_row(label, experiment, "relaxed_fraction", run.error)};
  }
  // The rows of each hold: from the end of its ramp (the step's level reached) to the end of
  // the hold (the next ramp leaves the level).
  std::vector<Row> rows;
  std::size_t i = 0;
  for (const double level : ref.stretches) {
    while (i < run.rows.size() && run.rows[i].stretch < level - 1e-12) {
      ++i;
    }
    if (i >= run.rows.size()) {
      break;
    }
    const double peak = run.rows[i].true_stress_MPa;
    std::size_t j = i;
    while (j + 1 < run.rows.size() && run.rows[j + 1].stretch <= level + 1e-12) {
      ++j;
    }
    Row r;
    r.material = label;
    r.experiment = experiment;
    r.quantity = fmt::format("relaxed_fraction at {:.0f} % strain", 100.0 * (level - 1.0));
    r.experiment_mean = 0.5 * (ref.relaxed_lo + ref.relaxed_hi);
    r.experiment_sd = 0.5 * (ref.relaxed_hi - ref.relaxed_lo);
    r.experiment_text = "ch. 3: 50-70 % relaxed";
    r.source_model = fmt::format("SR fit N-RMSE {:.1f} %", 100.0 * ref.source_fit_nrmse);
    r.value = peak > 0.0 ? 1.0 - run.rows[j].true_stress_MPa / peak : NAN;
    rows.push_back(banded(std::move(r)));
    i = j + 1;
  }
  return rows;
}

} // namespace dermadyn::validate
