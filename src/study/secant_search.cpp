// SearchMethod::secant: a threshold search that aims at an estimate of the threshold and
// keeps the bisection as its guarantee (scheduler.hpp).
//
// The estimate, from the search's path:
//  - with two runs below the threshold near failure (damage at least half the damage at
//    failure Df, the least max damage of the failing runs; the two highest, va < vb, with
//    Da < Db): the secant vb + (Df - Db) (vb - va) / (Db - Da);
//  - else the impact energy the lowest failing run had spent when the skin failed, as a
//    velocity sqrt(v^2 - u^2) with u its impactor's velocity at the failure, while it stands:
//    the upper bound's for one aimed step, a later one where it agrees with the one before
//    it within the tolerance, and in either case while no run below refutes it (one that did
//    not fail, far from failure). For a heavy, slow impactor the energy to failure barely
//    depends on the velocity, so this lands near the threshold from the upper bound's run
//    alone (40 g on the built-in study: 11.6 m/s, the threshold 11.0-11.2); for a light,
//    fast one it is off (10 g: 4.8 m/s, the threshold 35.5), and the bisection's steps take
//    over.
// The step tries a velocity 0.49 tolerance below the estimate (or above it, where that closes
// the bracket on its own), so that two runs either side of a good estimate close the bracket.
// Where there is no estimate, or the bracket refutes it (it lies outside), or two steps did
// not halve the bracket, the step is the bisection's midpoint: the search needs at most twice
// the bisection's steps.

#include "study/scheduler.hpp"
#include "study/search_bracket.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

namespace dermadyn::study {
namespace {

/// What the estimate was made of, for predicting a pending run's outcome (the speculation).
struct SecantState {
  ThresholdSearch search;
  double estimate = NAN;          ///< the threshold estimate the wanted velocity aims at
  double damage_at_failure = NAN; ///< least max damage of the failing runs
  double damage_at_lo = 0.0;      ///< max damage of the run at lo (0 while v_min stands in)
};

/// The velocities a step may take: multiples of tolerance / 64 (the midpoints too, where that
/// keeps them inside the bracket), so case ids stay short decimals (exact binary fractions for
/// a tolerance that is a power of two).
double on_grid(const StudyDefinition& study, double v) {
  const double grid = study.tolerance_m_s / 64.0;
  return std::round(v / grid) * grid;
}

/// The impact energy a failing run at v had spent when the skin failed, as a velocity:
/// sqrt(v^2 - u^2), u its impactor's velocity at the end of the run (minus its "rebound"),
/// which is its velocity at the failure. NaN where u is not below v.
double energy_velocity(double v, const CaseResult& r) {
  const double left = std::max(0.0, -r.impactor_rebound_m_s);
  return left < v ? std::sqrt(v * v - left * left) : NAN;
}

/// The estimate (NaN: none): the secant through the two highest damaged runs below the
/// threshold when both are near failure (damage at least half the damage at failure, where it
/// grows smoothly; further down the max damage moves in steps as the element that holds it
/// changes, and a long extrapolation goes far astray); else `energy`, the energy velocity of
/// the lowest failing run, while it stands:
/// - that run is the upper bound's, or its energy velocity agrees within the tolerance with
///   that of the failing run before it, `previous_energy` (where the energy to failure
///   changes with the velocity, successive ones walk down from above instead, a step each);
/// - and it is the search's latest run (`hi_is_latest`), or the run at lo since, aimed below
///   the estimate, found the skin near failure (`damage_at_lo`): one far from failure
///   refutes it.
double threshold_estimate(const StudyDefinition& study,
                          const std::vector<std::pair<double, double>>& damaged,
                          double damage_at_failure, double energy, double previous_energy,
                          bool hi_is_latest, double damage_at_lo) {
  const double near_failure = 0.5 * damage_at_failure;
  if (damaged.size() >= 2) {
    const auto [va, da] = damaged[damaged.size() - 2];
    const auto [vb, db] = damaged.back();
    if (db > da && vb > va && da >= near_failure) {
      return vb + (damage_at_failure - db) * (vb - va) / (db - da);
    }
  }
  const bool agrees =
      std::isnan(previous_energy) || std::abs(energy - previous_energy) <= study.tolerance_m_s;
  return agrees && (hi_is_latest || damage_at_lo >= near_failure) ? energy : NAN;
}

SecantState secant_core(const StudyDefinition& study, const VelocityLookup& at) {
  SecantState s;
  ThresholdSearch& b = s.search;
  b = ThresholdSearch{{}, NAN, NAN, false, {}, {}};
  const double v_min = study.velocity_min_m_s;
  const double v_max = study.velocity_max_m_s;
  const CaseResult* top = start_at_upper_bound(study, at, b);
  if (top == nullptr) {
    return s;
  }
  s.damage_at_failure = top->max_damage;
  std::vector<std::pair<double, double>> damaged; // (v, D) of the runs below, D > 0
  std::vector<double> widths{v_max - v_min};
  double energy = energy_velocity(v_max, *top); // of the lowest failing run
  double previous_energy = NAN;                 // of the one before it (none: the top)
  bool hi_is_latest = true;
  while (still_open(study, b.lo_m_s, b.hi_m_s)) {
    s.estimate = threshold_estimate(study, damaged, s.damage_at_failure, energy, previous_energy,
                                    hi_is_latest, s.damage_at_lo);
    const double v = secant_step(study, b.lo_m_s, b.hi_m_s, s.estimate, widths);
    const CaseResult* r = step_at(at, v, b);
    if (!r) {
      return s;
    }
    hi_is_latest = r->failed;
    if (r->failed) {
      b.hi_m_s = v;
      previous_energy = energy;
      energy = energy_velocity(v, *r);
      s.damage_at_failure = std::min(s.damage_at_failure, r->max_damage);
    } else {
      b.lo_m_s = v;
      s.damage_at_lo = r->max_damage;
      if (r->max_damage > 0.0) {
        damaged.emplace_back(v, r->max_damage);
      }
    }
    widths.push_back(b.hi_m_s - b.lo_m_s);
  }
  s.estimate = NAN;
  end_at_lower_bound(study, at, b);
  return s;
}

/// The outcome the state's estimate predicts for its wanted velocity v: above the estimate a
/// failure (at the damage at failure, having spent the estimate's energy), below it a run
/// that does not fail, with the damage on the line from the run at lo to the estimate.
CaseResult predicted(const SecantState& s, double v, bool fails) {
  CaseResult r;
  // The upper bound's run sets the damage at failure before anything is speculated; a store
  // that lost it (NULL) falls back on the built-in skins' value near the threshold.
  constexpr double kTypicalDamageAtFailure = 0.45;
  const double at_failure =
      std::isnan(s.damage_at_failure) ? kTypicalDamageAtFailure : s.damage_at_failure;
  r.failed = fails;
  if (fails) {
    r.max_damage = at_failure;
    const double e = std::isfinite(s.estimate) ? std::min(s.estimate, v) : v;
    r.impactor_rebound_m_s = -std::sqrt(v * v - e * e);
    return r;
  }
  const double lo = s.search.lo_m_s;
  const double d =
      std::isfinite(s.estimate) && s.estimate > lo
          ? s.damage_at_lo + (v - lo) * (at_failure - s.damage_at_lo) / (s.estimate - lo)
          : s.damage_at_lo;
  r.max_damage = std::clamp(d, 0.0, at_failure * (1.0 - 1e-9));
  return r;
}

/// Breadth first over the pending runs' two outcomes, each as predicted: the velocities the
/// search would want next (not yet run, not already listed), up to kSpeculativeCases. The
/// upper outcome (the run does not fail) first, as in the bisection's speculation.
std::vector<double> speculate(const StudyDefinition& study, const VelocityLookup& at,
                              const SecantState& first) {
  using Overlay = std::map<double, CaseResult>;
  std::vector<double> out;
  std::deque<std::pair<Overlay, SecantState>> open;
  open.emplace_back(Overlay{}, first);
  while (!open.empty() && out.size() < kSpeculativeCases) {
    auto [overlay, state] = std::move(open.front());
    open.pop_front();
    const double v = state.search.wanted.front();
    for (const bool fails : {false, true}) {
      Overlay next = overlay;
      next.emplace(v, predicted(state, v, fails));
      const VelocityLookup lookup = [&](double u) -> const CaseResult* {
        const auto it = next.find(u);
        return it != next.end() ? &it->second : at(u);
      };
      SecantState after = secant_core(study, lookup);
      if (after.search.wanted.empty() || out.size() >= kSpeculativeCases) {
        continue;
      }
      const double w = after.search.wanted.front();
      if (w != first.search.wanted.front() && std::find(out.begin(), out.end(), w) == out.end()) {
        out.push_back(w);
      }
      open.emplace_back(std::move(next), std::move(after));
    }
  }
  return out;
}

} // namespace

double secant_step(const StudyDefinition& study, double lo, double hi, double estimate,
                   const std::vector<double>& widths) {
  const double exact_mid = 0.5 * (lo + hi);
  const double grid_mid = on_grid(study, exact_mid);
  const double mid = lo < grid_mid && grid_mid < hi ? grid_mid : exact_mid;
  const std::size_t n = widths.size();
  // No estimate, one the bracket already refutes, or two steps that did not halve it.
  if (!(lo < estimate && estimate < hi) || (n >= 3 && widths[n - 1] > 0.5 * widths[n - 3])) {
    return mid;
  }
  const double tolerance = study.tolerance_m_s;
  const double below = on_grid(study, estimate - 0.49 * tolerance);
  const double above = on_grid(study, estimate + 0.49 * tolerance);
  // Below the estimate (a run that does not fail: the secant's next point), unless only the
  // run above closes the bracket on its own (if it fails); below is out of the bracket only
  // when above closes it.
  const bool below_closes = hi - below <= tolerance && below > lo;
  const bool above_closes = above - lo <= tolerance && above < hi;
  const double v_aimed = !below_closes && above_closes ? above : below;
  const double margin = 0.25 * tolerance;
  const double v = on_grid(study, std::clamp(v_aimed, lo + margin, hi - margin));
  return lo < v && v < hi ? v : mid;
}

ThresholdSearch secant_search(const StudyDefinition& study, int configuration, double mass_g,
                              const ResultLookup& lookup) {
  const VelocityLookup at = [&](double v) { return lookup(CaseSpec{configuration, mass_g, v}); };
  SecantState s = secant_core(study, at);
  // Nothing to speculate on while the upper bound is pending: its outcome sets the estimate.
  if (!s.search.wanted.empty() && !s.search.path.empty()) {
    s.search.speculative = speculate(study, at, s);
  }
  return std::move(s.search);
}

} // namespace dermadyn::study
