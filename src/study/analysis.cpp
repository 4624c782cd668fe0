#include "study/analysis.hpp"

#include "study/scheduler.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace dermadyn::study {

double presented_area_cm2(double radius_mm) {
  return std::numbers::pi * radius_mm * radius_mm / 100.0; // mm^2 -> cm^2
}

double sectional_density_g_cm2(double mass_g, double radius_mm) {
  return mass_g / presented_area_cm2(radius_mm);
}

double energy_density_J_cm2(double mass_g, double velocity_m_s, double radius_mm) {
  return 0.5 * (mass_g / 1000.0) * velocity_m_s * velocity_m_s / presented_area_cm2(radius_mm);
}

double momentum_density_Ns_cm2(double mass_g, double velocity_m_s, double radius_mm) {
  return (mass_g / 1000.0) * velocity_m_s / presented_area_cm2(radius_mm);
}

std::vector<CaseRow> study_rows(const StudyDefinition& study,
                                const std::map<std::string, CaseResult>& results) {
  // The store's ids of this study's grid and of any search velocity: match by prefix. A
  // threshold search keeps the cases of its path only: the speculative cases that workers
  // ran while they would have waited depend on the number of workers.
  const auto lookup = [&](const CaseSpec& c) -> const CaseResult* {
    const auto it = results.find(case_id(study, c));
    return it == results.end() ? nullptr : &it->second;
  };
  std::vector<CaseRow> rows;
  for (int k = 0; k < int(study.configurations.size()); ++k) {
    for (const double m : study.masses_g) {
      std::set<std::string> path;
      if (study.mode == Mode::threshold) {
        for (const double v : search(study, k, m, lookup).path) {
          path.insert(case_id(study, {k, m, v}));
        }
      }
      const std::string prefix = case_id(study, {k, m, 0.0});
      const std::string stem = prefix.substr(0, prefix.rfind("/v") + 2);
      for (auto it = results.lower_bound(stem); it != results.end(); ++it) {
        if (it->first.compare(0, stem.size(), stem) != 0) {
          break;
        }
        if (study.mode == Mode::threshold && !path.contains(it->first)) {
          continue;
        }
        const std::string v = it->first.substr(stem.size(), it->first.size() - stem.size() - 2);
        rows.push_back({k, m, std::stod(v), it->second});
      }
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const CaseRow& a, const CaseRow& b) {
    return std::tie(a.configuration, a.mass_g, a.velocity_m_s) <
           std::tie(b.configuration, b.mass_g, b.velocity_m_s);
  });
  return rows;
}

const char* status_key(ThresholdStatus s) {
  switch (s) {
  case ThresholdStatus::found:
    return "found";
  case ThresholdStatus::below_min:
    return "fails_at_lowest";
  case ThresholdStatus::above_max:
    return "no_failure";
  case ThresholdStatus::incomplete:
    return "incomplete";
  case ThresholdStatus::error:
    break;
  }
  return "error";
}

std::vector<Threshold> thresholds(const StudyDefinition& study, const std::vector<CaseRow>& rows) {
  std::vector<Threshold> out;
  for (int k = 0; k < int(study.configurations.size()); ++k) {
    const double r = study.configurations[std::size_t(k)].impactor_radius_mm;
    for (const double m : study.masses_g) {
      Threshold t{k,
                  m,
                  sectional_density_g_cm2(m, r),
                  ThresholdStatus::incomplete,
                  NAN,
                  NAN,
                  NAN,
                  NAN,
                  NAN,
                  NAN,
                  0};
      const CaseRow* at_hi = nullptr;
      bool error = false;
      for (const CaseRow& c : rows) { // velocity order
        if (c.configuration != k || c.mass_g != m) {
          continue;
        }
        ++t.cases;
        error = error || !c.result.ok;
        if (c.result.ok && c.result.max_damage > 0.0 && std::isnan(t.initiation_m_s)) {
          t.initiation_m_s = c.velocity_m_s;
        }
        if (c.result.ok && c.result.failed && !at_hi) {
          at_hi = &c;
        }
      }
      for (const CaseRow& c : rows) {
        if (c.configuration == k && c.mass_g == m && c.result.ok && !c.result.failed &&
            (!at_hi || c.velocity_m_s < at_hi->velocity_m_s)) {
          t.lo_m_s = c.velocity_m_s; // the last such, in velocity order: the highest
        }
      }
      if (at_hi) {
        t.hi_m_s = at_hi->velocity_m_s;
        t.energy_density_J_cm2 = energy_density_J_cm2(m, t.hi_m_s, r);
        t.momentum_density_Ns_cm2 = momentum_density_Ns_cm2(m, t.hi_m_s, r);
        t.failure_displacement_mm = at_hi->result.max_skin_displacement_mm;
      }
      if (error) {
        t.status = ThresholdStatus::error;
      } else if (t.cases == 0) {
        t.status = ThresholdStatus::incomplete;
      } else if (!at_hi) {
        t.status = ThresholdStatus::above_max;
      } else {
        t.status = std::isnan(t.lo_m_s) ? ThresholdStatus::below_min : ThresholdStatus::found;
      }
      out.push_back(t);
    }
  }
  return out;
}

std::vector<InjuryResponse> injury_responses(const StudyDefinition& study,
                                             const std::vector<CaseRow>& rows) {
  std::vector<InjuryResponse> out;
  for (int k = 0; k < int(study.configurations.size()); ++k) {
    const double r = study.configurations[std::size_t(k)].impactor_radius_mm;
    InjuryResponse ir{k, {}, std::nullopt, ""};
    double d_max = 0.0;
    for (const CaseRow& c : rows) {
      if (c.configuration == k && c.result.ok) {
        d_max = std::max(d_max, c.result.max_damage);
      }
    }
    std::vector<double> x;
    std::vector<double> y;
    for (const CaseRow& c : rows) {
      if (c.configuration != k || !c.result.ok) {
        continue;
      }
      const double d =
          c.result.failed ? 1.0 : (d_max > 0.0 ? std::min(1.0, c.result.max_damage / d_max) : 0.0);
      ir.points.push_back({energy_density_J_cm2(c.mass_g, c.velocity_m_s, r), d});
      x.push_back(ir.points.back().energy_density_J_cm2);
      y.push_back(d);
    }
    if (d_max <= 0.0) {
      ir.note = "no case reached damage";
    } else if (x.size() < 3) {
      ir.note = "fewer than 3 cases";
    } else {
      ir.fit = fit::fit_weibull(x, y);
    }
    out.push_back(std::move(ir));
  }
  return out;
}

double threshold_velocity_at(const std::vector<Threshold>& ts, int configuration,
                             double sectional_density_g_cm2) {
  const double sd = sectional_density_g_cm2;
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

std::vector<Munition> less_lethal_munitions() {
  // Table 13 of the source; a published range gives one row for each end.
  return {
      {"12-gauge fin stabilized round", 9.25, 5.8, 152}, {"0.32 calibre rubber ball", 4.1, 0.3, 91},
      {"0.60 calibre rubber ball", 7.5, 2.5, 99},        {"sponge round", 20, 26, 99},
      {"baton round (light)", 17.75, 11.2, 79},          {"baton round (heavy)", 17.75, 30.8, 99},
      {"0.68 calibre paintball", 8.636, 3, 86}};
}

std::vector<LiteratureThreshold> literature_thresholds() {
  constexpr double grain_g = 0.06479891;
  // DiMaio et al. 1982, perforation of human legs: pellet and bullet diameters of the calibres.
  const auto dimaio = [&](const char* what, double diameter_mm, double grains, double v) {
    const double m = grains * grain_g;
    const double e = energy_density_J_cm2(m, v, 0.5 * diameter_mm);
    return LiteratureThreshold{
        "DiMaio et al. 1982", what, e, e, sectional_density_g_cm2(m, 0.5 * diameter_mm), v};
  };
  // Bir et al.'s 12-gauge rubber round is table 13's "12-gauge fin stabilized round".
  double twelve_gauge = NAN;
  for (const Munition& m : less_lethal_munitions()) {
    if (m.name.starts_with("12-gauge")) {
      twelve_gauge = sectional_density_g_cm2(m.mass_g, m.radius_mm);
    }
  }
  return {{"Bir et al. 2005", "skin penetration, 12-gauge rubber round (PMHS)", 33.14, 55.9, NAN,
           NAN, twelve_gauge},
          {"Bir et al. 2005", "50% risk, anterior to posterior rib", 23.99, 52.74, NAN, NAN,
           twelve_gauge},
          dimaio(".177 pellet 8.25 gr", 4.5, 8.25, 101),
          dimaio(".22 pellet 16.5 gr", 5.59, 16.5, 75),
          dimaio(".38 round-nose lead 113 gr", 9.07, 113, 58),
          {"Jussila et al. 2005", "threshold velocity 94 +- 4 m/s", NAN, NAN, NAN, 94}};
}

} // namespace dermadyn::study
