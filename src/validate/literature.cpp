#include "validate/literature.hpp"

#include "study/analysis.hpp"
#include "study/results_store.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::validate {

std::vector<Row> literature_rows(const std::filesystem::path& study_dir) {
  const std::filesystem::path db = study_dir / "results.sqlite";
  if (!std::filesystem::is_regular_file(db)) {
    throw std::runtime_error(
        fmt::format("--study {}: no results store {} (run dermadyn study ... --out {})",
                    study_dir.string(), db.string(), study_dir.string()));
  }
  const study::ResultsStore store(db);
  const study::StudyDefinition s = store.study();
  std::map<std::string, study::CaseResult> results;
  for (const auto& [id, c] : store.cases()) {
    results.emplace(id, c.result);
  }
  const std::vector<study::Threshold> ts = study::thresholds(s, study::study_rows(s, results));
  std::vector<Row> rows;
  for (int k = 0; k < int(s.configurations.size()); ++k) {
    const study::Configuration& c = s.configurations[std::size_t(k)];
    const double area = study::presented_area_cm2(c.impactor_radius_mm);
    const auto energy_at = [&](double sd) {
      const double v = study::threshold_velocity_at(ts, k, sd);
      return study::energy_density_J_cm2(sd * area, v, c.impactor_radius_mm);
    };
    for (const study::LiteratureThreshold& l : study::literature_thresholds()) {
      Row r;
      r.material = "study " + c.name;
      r.experiment = fmt::format("threshold, {}: {}", l.source, l.what);
      if (std::isfinite(l.sectional_density_g_cm2)) {
        r.quantity = "energy_density_J_cm2 (model / experiment)";
        r.experiment_text =
            fmt::format("{:.3g} J/cm² at {:.3g} g/cm² ({:g} m/s)", l.energy_density_lo_J_cm2,
                        l.sectional_density_g_cm2, l.velocity_m_s);
        r.value = energy_at(l.sectional_density_g_cm2);
        r.note = std::isfinite(r.value)
                     ? fmt::format("ratio {:.3g}", r.value / l.energy_density_lo_J_cm2)
                     : "sectional density outside the study's masses";
      } else if (std::isfinite(l.energy_density_lo_J_cm2)) {
        const double sd = l.projectile_sectional_density_g_cm2;
        r.quantity = "energy_density_J_cm2 at the 12-gauge round's sectional density";
        r.experiment_mean = 0.5 * (l.energy_density_lo_J_cm2 + l.energy_density_hi_J_cm2);
        r.experiment_sd = 0.5 * (l.energy_density_hi_J_cm2 - l.energy_density_lo_J_cm2);
        r.experiment_text = fmt::format("{:.4g}-{:.4g} J/cm²", l.energy_density_lo_J_cm2,
                                        l.energy_density_hi_J_cm2);
        r.value = energy_at(sd);
        const std::string ratio =
            fmt::format("ratio {:.3g}-{:.3g} at {:.3g} g/cm²", r.value / l.energy_density_hi_J_cm2,
                        r.value / l.energy_density_lo_J_cm2, sd);
        if (std::isfinite(r.value)) {
          r = banded(std::move(r));
          r.note = ratio + "; " + r.note;
        } else {
          r.note = "sectional density outside the study's masses";
        }
      } else {
        r.quantity = "threshold_velocity_m_s";
        r.experiment_text =
            fmt::format("{:g} m/s (no sectional density published here)", l.velocity_m_s);
        double lo = INFINITY;
        double hi = -INFINITY;
        for (const study::Threshold& t : ts) {
          if (t.configuration == k && t.status == study::ThresholdStatus::found) {
            lo = std::min(lo, t.hi_m_s);
            hi = std::max(hi, t.hi_m_s);
          }
        }
        r.note = std::isfinite(lo) ? fmt::format("model thresholds {:.4g}-{:.4g} m/s over the "
                                                 "study's masses: ratio {:.3g}-{:.3g}",
                                                 lo, hi, lo / l.velocity_m_s, hi / l.velocity_m_s)
                                   : "no threshold found";
      }
      rows.push_back(std::move(r));
    }
  }
  return rows;
}

} // namespace dermadyn::validate
