// The impact study's pure parts: densities, the scheduler's matrix and bisection (against a
// synthetic threshold, with resume and parallel hand-out), the threshold and injury-response
// analyses, the results store and the study file reader.

#include "io/input_error.hpp"
#include "study/analysis.hpp"
#include "study/results_store.hpp"
#include "study/runner.hpp"
#include "study/scheduler.hpp"
#include "study/study_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <set>
#include <sqlite3.h>
#include <sstream>

namespace dermadyn::study {
namespace {

StudyDefinition small_study(Mode mode) {
  StudyDefinition s;
  s.source = "test";
  s.mode = mode;
  s.masses_g = {1, 40};
  s.velocity_min_m_s = 5;
  s.velocity_max_m_s = 150;
  s.velocity_step_m_s = 5;
  s.tolerance_m_s = 1;
  s.search = SearchMethod::bisection; // the StudySecant tests set the secant
  s.configurations = {builtin_configuration("baseline")};
  return s;
}

/// A synthetic skin: fails at and above a threshold that falls with mass; damage grows from
/// half of it.
CaseResult synthetic(const CaseSpec& c) {
  const double threshold = c.mass_g < 10 ? 97.3 : 23.1;
  CaseResult r;
  r.failed = c.velocity_m_s >= threshold;
  r.max_damage = r.failed ? 0.45 : std::max(0.0, 0.45 * (2.0 * c.velocity_m_s / threshold - 1));
  return r;
}

using Outcome = std::function<CaseResult(const CaseSpec&)>;

/// A synthetic impact for the secant: fails at and above `threshold`; below it the max damage
/// grows as (v / threshold)^3 from a third of it to 0.45 at the threshold, and a failing run's
/// reaches a little more the faster it is (0.54 far above, as in the built-in study); a
/// failing impactor is left with the velocity that would have spent the energy of
/// `energy_threshold`
/// (the secant's first estimate: the true threshold when the two agree).
Outcome impact(double threshold, double energy_threshold) {
  return [=](const CaseSpec& c) {
    const double v = c.velocity_m_s;
    CaseResult r;
    r.failed = v >= threshold;
    const double x = std::max(0.0, (v / threshold - 1.0 / 3.0) * 1.5);
    r.max_damage = r.failed ? 0.45 + 0.09 * (1.0 - threshold / v) : 0.45 * x * x * x;
    r.impactor_rebound_m_s =
        r.failed ? -std::sqrt(std::max(0.0, v * v - energy_threshold * energy_threshold)) : 0.1;
    return r;
  };
}

/// Runs the scheduler to the end; returns every case handed out, in order.
std::vector<std::string> drive(Scheduler& s, const StudyDefinition& d, const Outcome& outcome,
                               int at_most = 1 << 30) {
  std::vector<std::string> ids;
  while (!s.finished() && int(ids.size()) < at_most) {
    const std::optional<CaseSpec> c = s.next();
    EXPECT_TRUE(c.has_value()); // one worker: never waits
    ids.push_back(case_id(d, *c));
    s.record(*c, outcome(*c));
  }
  return ids;
}

/// The same on the synthetic skin.
std::vector<std::string> drive(Scheduler& s, const StudyDefinition& d, int at_most = 1 << 30) {
  return drive(s, d, synthetic, at_most);
}

TEST(StudyDensities, SourceImpactorValues) {
  // Reference data: 0.68 calibre, area 2.343 cm^2; 1 g -> 0.427, 40 g -> 17.07 g/cm^2.
  EXPECT_NEAR(presented_area_cm2(8.636), 2.343, 5e-4);
  EXPECT_NEAR(sectional_density_g_cm2(1, 8.636), 0.427, 5e-4);
  EXPECT_NEAR(sectional_density_g_cm2(40, 8.636), 17.07, 5e-3);
  // 0.5 * 0.003 kg * (86 m/s)^2 / 2.343 cm^2 (the paintball of table 13).
  EXPECT_NEAR(energy_density_J_cm2(3, 86, 8.636), 0.5 * 0.003 * 86 * 86 / 2.3430, 1e-3);
  EXPECT_NEAR(momentum_density_Ns_cm2(3, 86, 8.636), 0.003 * 86 / 2.3430, 1e-4);
}

TEST(StudyScheduler, MatrixRunsEveryCaseOnce) {
  const StudyDefinition d = small_study(Mode::matrix);
  Scheduler s(d, {});
  const std::vector<std::string> ids = drive(s, d);
  EXPECT_EQ(ids.size(), 60u);
  EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), 60u);
  EXPECT_EQ(s.planned(), 60);
}

TEST(StudyScheduler, MatrixHandsOutTheLongestExpectedCasesOfAllConfigurationsFirst) {
  // Two configurations, the second three times the cost per simulated ms: its heavy, slow
  // cases come first, the first's light, fast ones last, each case no longer than the one
  // before (longest processing time first).
  StudyDefinition d = small_study(Mode::matrix);
  d.configurations.push_back(builtin_configuration("ra-sphere"));
  const std::vector<double> per_ms{1.0, 3.0};
  Scheduler s(d, {}, per_ms);
  const double total = s.expected_cost_left();
  std::vector<CaseSpec> order;
  double run = 0.0;
  while (!s.finished()) {
    const std::optional<CaseSpec> c = s.next();
    ASSERT_TRUE(c.has_value());
    order.push_back(*c);
    s.record(*c, synthetic(*c));
    run += s.expected_cost(*c);
    EXPECT_NEAR(s.expected_cost_left(), total - run, 1e-9 * total); // what the ETA scales
  }
  ASSERT_EQ(order.size(), 120u);
  EXPECT_NEAR(s.expected_cost_left(), 0.0, 1e-9 * total);
  EXPECT_TRUE(std::isnan(Scheduler(small_study(Mode::threshold), {}).expected_cost_left()));
  EXPECT_EQ(order.front().configuration, 1);
  EXPECT_EQ(order.front().mass_g, 40);
  EXPECT_EQ(order.front().velocity_m_s, 5);
  EXPECT_EQ(order.back().configuration, 0);
  EXPECT_EQ(order.back().mass_g, 1);
  EXPECT_EQ(order.back().velocity_m_s, 150);
  for (std::size_t i = 1; i < order.size(); ++i) {
    const auto cost = [&](const CaseSpec& c) {
      return expected_case_cost(per_ms[std::size_t(c.configuration)], c.mass_g, c.velocity_m_s);
    };
    EXPECT_GE(cost(order[i - 1]), cost(order[i])) << i;
  }
  // The cost's scaling: m^(2/5) v^(-1/5).
  EXPECT_NEAR(expected_case_cost(2.0, 32.0, 1.0) / expected_case_cost(2.0, 1.0, 1.0), 4.0, 1e-12);
  EXPECT_NEAR(expected_case_cost(1.0, 1.0, 32.0), 0.5, 1e-12);
  // One cost per configuration, or none.
  EXPECT_THROW(Scheduler(d, {}, {1.0}), std::logic_error);
}

TEST(StudyScheduler, BisectionBracketsTheThresholdWithinTolerance) {
  const StudyDefinition d = small_study(Mode::threshold);
  Scheduler s(d, {});
  const std::vector<std::string> ids = drive(s, d);
  EXPECT_LE(int(ids.size()), s.planned());
  const auto lookup = [&](const CaseSpec& c) -> const CaseResult* {
    const auto it = s.results().find(case_id(d, c));
    return it == s.results().end() ? nullptr : &it->second;
  };
  for (const auto& [mass, threshold] : {std::pair{1.0, 97.3}, std::pair{40.0, 23.1}}) {
    const ThresholdSearch b = bisect(d, 0, mass, lookup);
    EXPECT_TRUE(b.wanted.empty());
    EXPECT_LT(b.lo_m_s, threshold);
    EXPECT_GE(b.hi_m_s, threshold);
    EXPECT_LE(b.hi_m_s - b.lo_m_s, d.tolerance_m_s);
  }
  // The matrix bracket and the bisection's overlap (the analysis reads both the same way).
  const StudyDefinition m = small_study(Mode::matrix);
  Scheduler sm(m, {});
  drive(sm, m);
  const std::vector<Threshold> tm = thresholds(m, study_rows(m, sm.results()));
  const std::vector<Threshold> tt = thresholds(d, study_rows(d, s.results()));
  ASSERT_EQ(tm.size(), tt.size());
  for (std::size_t i = 0; i < tm.size(); ++i) {
    EXPECT_EQ(tm[i].status, ThresholdStatus::found);
    EXPECT_LT(std::max(tm[i].lo_m_s, tt[i].lo_m_s), std::min(tm[i].hi_m_s, tt[i].hi_m_s));
    EXPECT_LE(tm[i].hi_m_s - tm[i].lo_m_s, d.velocity_step_m_s);
  }
}

TEST(StudyScheduler, BisectionEndsAtTheVelocitiesResolution) {
  // A tolerance under a double's spacing near the threshold: the search must stop where the
  // midpoint rounds onto an end, not ask for it again (it spun forever before).
  StudyDefinition d = small_study(Mode::threshold);
  d.tolerance_m_s = 1e-300;
  d.masses_g = {1};
  Scheduler s(d, {});
  const std::vector<std::string> ids = drive(s, d, 10000);
  EXPECT_TRUE(s.finished());
  EXPECT_LT(ids.size(), 100u); // about 53 halvings of a 145 m/s bracket, and both bounds
  EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), ids.size());
  const auto lookup = [&](const CaseSpec& c) -> const CaseResult* {
    const auto it = s.results().find(case_id(d, c));
    return it == s.results().end() ? nullptr : &it->second;
  };
  const ThresholdSearch b = bisect(d, 0, 1, lookup);
  EXPECT_TRUE(b.wanted.empty());
  EXPECT_EQ(std::nextafter(b.lo_m_s, 1000.0), b.hi_m_s);
  EXPECT_EQ(b.hi_m_s, 97.3);
}

TEST(StudyScheduler, BoundsOutsideTheThreshold) {
  StudyDefinition d = small_study(Mode::threshold);
  d.velocity_max_m_s = 20; // 1 g never fails; 40 g fails at neither end
  d.velocity_min_m_s = 5;
  Scheduler s(d, {});
  EXPECT_EQ(drive(s, d).size(), 2u); // the upper bound of each mass, no bisection
  const std::vector<Threshold> t = thresholds(d, study_rows(d, s.results()));
  EXPECT_EQ(t[0].status, ThresholdStatus::above_max);
  EXPECT_EQ(t[1].status, ThresholdStatus::above_max);
  d.velocity_min_m_s = 30;
  d.velocity_max_m_s = 40; // 40 g fails at the lowest already
  Scheduler s2(d, {});
  drive(s2, d);
  EXPECT_TRUE(s2.results().contains(case_id(d, {0, 40, 30}))) << "the lower bound was run";
  EXPECT_EQ(thresholds(d, study_rows(d, s2.results()))[1].status, ThresholdStatus::below_min);
}

TEST(StudyScheduler, RunsTheLowerBoundOnlyWhenTheSearchEndsNextToIt) {
  StudyDefinition d = small_study(Mode::threshold);
  Scheduler s(d, {}); // thresholds 97.3 and 23.1: midpoints below both do not fail
  drive(s, d);
  for (const double mass : d.masses_g) {
    EXPECT_FALSE(s.results().contains(case_id(d, {0, mass, d.velocity_min_m_s}))) << mass;
  }
  d.masses_g = {40};
  d.velocity_min_m_s = 23.0; // 23.1 lies within the tolerance of it: midpoints 31, 27, 25, 24
  d.velocity_max_m_s = 39.0; // all fail
  Scheduler s2(d, {});
  EXPECT_EQ(drive(s2, d).size(), 6u);
  const auto lookup = [&](const CaseSpec& c) -> const CaseResult* {
    const auto it = s2.results().find(case_id(d, c));
    return it == s2.results().end() ? nullptr : &it->second;
  };
  const ThresholdSearch b = bisect(d, 0, 40, lookup);
  EXPECT_EQ(b.path, (std::vector<double>{39, 31, 27, 25, 24, 23}));
  EXPECT_EQ(b.lo_m_s, 23.0);
  EXPECT_EQ(b.hi_m_s, 24.0);
  const Threshold t = thresholds(d, study_rows(d, s2.results()))[0];
  EXPECT_EQ(t.status, ThresholdStatus::found);
  EXPECT_EQ(t.lo_m_s, 23.0);
}

TEST(StudyScheduler, ResumeContinuesWithoutRepeating) {
  const StudyDefinition d = small_study(Mode::threshold);
  Scheduler whole(d, {});
  const std::vector<std::string> all = drive(whole, d);
  Scheduler first(d, {});
  const std::vector<std::string> before = drive(first, d, 5);
  Scheduler resumed(d, first.results()); // what the store holds
  const std::vector<std::string> after = drive(resumed, d);
  std::vector<std::string> joined = before;
  joined.insert(joined.end(), after.begin(), after.end());
  EXPECT_EQ(std::set<std::string>(joined.begin(), joined.end()),
            std::set<std::string>(all.begin(), all.end()));
  EXPECT_EQ(joined.size(), all.size()); // nothing run twice
}

TEST(StudyScheduler, HandsOutTheUpperBoundThenItsMidpointsThenWaits) {
  StudyDefinition d = small_study(Mode::threshold);
  d.masses_g = {40};
  Scheduler s(d, {});
  std::vector<CaseSpec> out;
  while (const std::optional<CaseSpec> c = s.next()) {
    out.push_back(*c);
  }
  // The upper bound, then the midpoints the search may want if it fails, nearest first.
  ASSERT_EQ(out.size(), 1 + kSpeculativeCases);
  EXPECT_DOUBLE_EQ(out[0].velocity_m_s, 150);
  EXPECT_DOUBLE_EQ(out[1].velocity_m_s, 77.5);
  EXPECT_DOUBLE_EQ(out[2].velocity_m_s, 113.75);
  EXPECT_DOUBLE_EQ(out[3].velocity_m_s, 41.25);
  EXPECT_FALSE(s.finished());
  s.record(out[1], synthetic(out[1]));
  EXPECT_FALSE(s.next()) << "the search waits on the upper bound";
  s.record(out[0], synthetic(out[0]));
  EXPECT_FALSE(s.finished());
}

/// Runs the scheduler with up to `workers` cases at a time, each taking one step; returns the
/// steps to the end.
int drive_in_steps(Scheduler& s, int workers, const Outcome& outcome = synthetic) {
  int steps = 0;
  while (!s.finished()) {
    std::vector<CaseSpec> running;
    while (int(running.size()) < workers) {
      const std::optional<CaseSpec> c = s.next();
      if (!c) {
        break;
      }
      running.push_back(*c);
    }
    EXPECT_FALSE(running.empty()) << "not finished, yet nothing to run";
    if (running.empty()) {
      break;
    }
    for (const CaseSpec& c : running) {
      s.record(c, outcome(c));
    }
    ++steps;
  }
  return steps;
}

TEST(StudyScheduler, IdleWorkersRunTheNextMidpointsWithoutChangingTheSearch) {
  StudyDefinition d = small_study(Mode::threshold);
  d.masses_g = {40}; // one search: without speculation a second worker would only wait
  Scheduler one(d, {});
  const int serial = drive_in_steps(one, 1);
  Scheduler two(d, {});
  const int parallel = drive_in_steps(two, 2);
  Scheduler three(d, {});
  drive_in_steps(three, 3);
  const auto lookup = [](const Scheduler& s, const StudyDefinition& study) {
    return [&s, &study](const CaseSpec& c) -> const CaseResult* {
      const auto it = s.results().find(case_id(study, c));
      return it == s.results().end() ? nullptr : &it->second;
    };
  };
  const ThresholdSearch b1 = bisect(d, 0, 40, lookup(one, d));
  EXPECT_EQ(int(b1.path.size()), serial); // one worker runs the path only
  // The upper bound and the first midpoint run together; then each step settles at least
  // one midpoint and, when the speculative one was the right guess, two.
  EXPECT_LT(parallel, serial - 2) << "serial " << serial << " steps";
  EXPECT_GT(two.results().size(), one.results().size()) << "speculative cases were run";
  for (const Scheduler* s : {&two, &three}) {
    const ThresholdSearch b = bisect(d, 0, 40, lookup(*s, d));
    EXPECT_EQ(b.lo_m_s, b1.lo_m_s);
    EXPECT_EQ(b.hi_m_s, b1.hi_m_s);
    EXPECT_EQ(b.path, b1.path);
    // The analyses read the path only: the same rows whatever ran beside it.
    const std::vector<CaseRow> rows = study_rows(d, s->results());
    const std::vector<CaseRow> rows1 = study_rows(d, one.results());
    ASSERT_EQ(rows.size(), rows1.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      EXPECT_EQ(rows[i].velocity_m_s, rows1[i].velocity_m_s);
      EXPECT_EQ(rows[i].result.failed, rows1[i].result.failed);
      EXPECT_EQ(rows[i].result.max_damage, rows1[i].result.max_damage);
    }
  }
  std::printf("measured: speculative bisection, one search: %d steps on 1 worker, %d on 2\n",
              serial, parallel);
}

/// The searches of one mass on an outcome, on one worker: the cases run and the bracket.
std::pair<std::size_t, ThresholdSearch> one_search(StudyDefinition d, SearchMethod method,
                                                   const Outcome& outcome) {
  d.search = method;
  d.masses_g = {10};
  Scheduler s(d, {});
  const std::size_t cases = drive(s, d, outcome).size();
  const auto lookup = [&](const CaseSpec& c) -> const CaseResult* {
    const auto it = s.results().find(case_id(d, c));
    return it == s.results().end() ? nullptr : &it->second;
  };
  EXPECT_LE(int(cases), s.planned());
  return {cases, search(d, 0, 10, lookup)};
}

TEST(StudySecant, BracketsTheThresholdWithinToleranceInFewerCases) {
  const StudyDefinition d = small_study(Mode::threshold);
  std::size_t secant_cases = 0;
  std::size_t bisection_cases = 0;
  // Thresholds across the range, with the energy estimate right (a heavy impactor: the search
  // ends in three runs) and 30 % low (a light one, whose skin fails before the energy says:
  // the bisection's count, or one or two more).
  for (const double threshold : {11.1, 23.1, 49.2, 59.9, 97.3}) {
    for (const double energy_share : {1.0, 0.7}) {
      const Outcome outcome = impact(threshold, energy_share * threshold);
      const auto [n, b] = one_search(d, SearchMethod::secant, outcome);
      const auto [n_bisection, b_bisection] = one_search(d, SearchMethod::bisection, outcome);
      EXPECT_TRUE(b.wanted.empty());
      EXPECT_LT(b.lo_m_s, threshold) << threshold << " " << energy_share;
      EXPECT_GE(b.hi_m_s, threshold) << threshold << " " << energy_share;
      EXPECT_LE(b.hi_m_s - b.lo_m_s, d.tolerance_m_s);
      if (energy_share == 1.0) {
        EXPECT_LE(n, 3u) << threshold;
        secant_cases += n;
        bisection_cases += n_bisection;
      } else {
        EXPECT_LE(n, n_bisection + 2) << threshold;
      }
      // The bracket's velocities are on the search's grid of 1/64 m/s: short case ids.
      EXPECT_EQ(std::fmod(b.lo_m_s * 64.0, 1.0), 0.0) << case_id(d, {0, 10, b.lo_m_s});
      EXPECT_EQ(std::fmod(b.hi_m_s * 64.0, 1.0), 0.0) << case_id(d, {0, 10, b.hi_m_s});
    }
  }
  std::printf("measured: 5 searches with a true energy estimate, on 1 worker: secant %zu cases, "
              "bisection %zu\n",
              secant_cases, bisection_cases);
}

TEST(StudySecant, TheSecantOfTwoRunsNearFailureClosesTheBracket) {
  // No energy estimate (the impactor stopped at the failure: sqrt(v^2 - 0) = v, refuted by the
  // bracket at once): bisection until two runs below lie near failure (41.25 and 59.375 m/s,
  // damage growing linearly), then the secant's two runs either side of its estimate.
  const StudyDefinition d = small_study(Mode::threshold);
  const double threshold = 61.3;
  const Outcome linear = [&](const CaseSpec& c) {
    CaseResult r = impact(threshold, 0.0)(c);
    r.impactor_rebound_m_s = r.failed ? 0.0 : 0.1;
    r.max_damage = r.failed ? 0.45 : std::max(0.0, 0.45 * (c.velocity_m_s - 10.0) / 51.3);
    return r;
  };
  const auto [n, b] = one_search(d, SearchMethod::secant, linear);
  const auto [n_bisection, b_bisection] = one_search(d, SearchMethod::bisection, linear);
  EXPECT_LT(b.lo_m_s, threshold);
  EXPECT_GE(b.hi_m_s, threshold);
  EXPECT_LE(n + 3, n_bisection);
}

TEST(StudySecant, AMisleadingEstimateStillEndsWithinTwiceTheBisection) {
  // Damage that tells the secant nothing useful: flat under the threshold, or falling; the
  // energy estimate far off either way. The bisection steps bound the search.
  const StudyDefinition d = small_study(Mode::threshold);
  const double threshold = 37.7;
  const std::vector<Outcome> outcomes = {
      [&](const CaseSpec& c) {
        CaseResult r = impact(threshold, 5.0)(c);
        r.max_damage = r.failed ? 0.45 : 0.2;
        return r;
      },
      [&](const CaseSpec& c) {
        CaseResult r = impact(threshold, 140.0)(c);
        r.max_damage = r.failed ? 0.45 : 0.44 * (1.0 - c.velocity_m_s / threshold) + 0.001;
        return r;
      },
      [&](const CaseSpec& c) {
        CaseResult r = impact(threshold, 0.0)(c);
        r.max_damage = r.failed ? 0.9 : 0.01 * c.velocity_m_s / threshold;
        return r;
      }};
  const int halvings = int(std::ceil(std::log2(145.0)));
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const auto [n, b] = one_search(d, SearchMethod::secant, outcomes[i]);
    EXPECT_LT(b.lo_m_s, threshold) << i;
    EXPECT_GE(b.hi_m_s, threshold) << i;
    EXPECT_LE(b.hi_m_s - b.lo_m_s, d.tolerance_m_s) << i;
    EXPECT_LE(int(n), 2 + 2 * halvings) << i;
  }
}

TEST(StudySecant, StepsAimBelowTheEstimateOrCloseTheBracket) {
  const StudyDefinition d = small_study(Mode::threshold); // tolerance 1
  // 0.49 below the estimate, on the grid of 1/64.
  EXPECT_EQ(secant_step(d, 20, 60, 40, {140, 40}), 40 - 31.0 / 64);
  // An estimate next to lo: above it, which closes the bracket if it fails.
  EXPECT_EQ(secant_step(d, 39.8, 60, 40, {140, 20.2}), 40 + 31.0 / 64);
  // An estimate next to hi: below it, which closes the bracket if it does not fail.
  EXPECT_EQ(secant_step(d, 20, 40.2, 40, {140, 20.2}), 40 - 31.0 / 64);
  // An estimate 0.3 above lo, so that below is out of the bracket: above, which closes it.
  EXPECT_EQ(secant_step(d, 20, 60, 20.3, {140, 40}), 20.796875); // 20.7844 on the grid
  // 0.6 above lo: below, held a quarter tolerance inside the bracket.
  EXPECT_EQ(secant_step(d, 20, 60, 20.6, {140, 40}), 20.25);
  // An estimate the bracket refutes: the midpoint.
  EXPECT_EQ(secant_step(d, 20, 60, 100, {140, 40}), 40);
  EXPECT_EQ(secant_step(d, 20, 60, -5, {140, 40}), 40);
  // No estimate, or two steps that did not halve the bracket: the midpoint.
  EXPECT_EQ(secant_step(d, 20, 60, NAN, {140, 40}), 40);
  EXPECT_EQ(secant_step(d, 20, 60, 41, {70, 50, 40}), 40);
  EXPECT_EQ(secant_step(d, 20, 60, 41, {90, 50, 40}), 41 - 31.0 / 64);
}

TEST(StudySecant, IdleWorkersRunPredictedStepsWithoutChangingTheSearch) {
  StudyDefinition d = small_study(Mode::threshold);
  d.search = SearchMethod::secant;
  d.masses_g = {40};
  const Outcome outcome = impact(11.1, 9.0);
  Scheduler one(d, {});
  const int serial = drive_in_steps(one, 1, outcome);
  Scheduler two(d, {});
  const int parallel = drive_in_steps(two, 2, outcome);
  const auto lookup = [](const Scheduler& s, const StudyDefinition& study) {
    return [&s, &study](const CaseSpec& c) -> const CaseResult* {
      const auto it = s.results().find(case_id(study, c));
      return it == s.results().end() ? nullptr : &it->second;
    };
  };
  const ThresholdSearch b1 = search(d, 0, 40, lookup(one, d));
  const ThresholdSearch b2 = search(d, 0, 40, lookup(two, d));
  EXPECT_EQ(int(b1.path.size()), serial);
  EXPECT_EQ(b2.path, b1.path);
  EXPECT_EQ(b2.lo_m_s, b1.lo_m_s);
  EXPECT_EQ(b2.hi_m_s, b1.hi_m_s);
  EXPECT_LE(parallel, serial);
  EXPECT_GT(two.results().size(), one.results().size()) << "speculative cases were run";
  std::printf("measured: speculative secant, one search: %d steps on 1 worker, %d on 2\n", serial,
              parallel);
}

TEST(StudySecant, ResumeContinuesWithoutRepeating) {
  StudyDefinition d = small_study(Mode::threshold);
  d.search = SearchMethod::secant;
  const Outcome outcome = [](const CaseSpec& c) {
    return impact(c.mass_g < 10 ? 97.3 : 23.1, c.mass_g < 10 ? 70.0 : 23.1)(c);
  };
  Scheduler whole(d, {});
  const std::vector<std::string> all = drive(whole, d, outcome);
  Scheduler first(d, {});
  const std::vector<std::string> before = drive(first, d, outcome, 4);
  Scheduler resumed(d, first.results());
  const std::vector<std::string> after = drive(resumed, d, outcome);
  std::vector<std::string> joined = before;
  joined.insert(joined.end(), after.begin(), after.end());
  EXPECT_EQ(joined, all);
}

TEST(StudyAnalysis, InjuryResponseRecoversAWeibull) {
  // Normalised damage laid on a known Weibull in energy density.
  StudyDefinition d = small_study(Mode::matrix);
  std::map<std::string, CaseResult> results;
  const double r = d.configurations[0].impactor_radius_mm;
  for (const double m : d.masses_g) {
    for (const double v : d.velocities_m_s()) {
      CaseResult c;
      const double p = fit::weibull_cdf(energy_density_J_cm2(m, v, r), 20.0, 2.5);
      c.failed = p > 0.999;
      c.max_damage = 0.45 * p;
      results.emplace(case_id(d, {0, m, v}), c);
    }
  }
  const std::vector<InjuryResponse> ir = injury_responses(d, study_rows(d, results));
  ASSERT_EQ(ir.size(), 1u);
  ASSERT_TRUE(ir[0].fit);
  EXPECT_NEAR(ir[0].fit->scale, 20.0, 0.2);
  EXPECT_NEAR(ir[0].fit->shape, 2.5, 0.1);
  EXPECT_GT(ir[0].fit->r2, 0.999);
}

TEST(StudyAnalysis, DamageInitiationAndFailureDisplacement) {
  const StudyDefinition d = small_study(Mode::matrix);
  Scheduler s(d, {});
  drive(s, d);
  const std::vector<Threshold> t = thresholds(d, study_rows(d, s.results()));
  EXPECT_DOUBLE_EQ(t[1].hi_m_s, 25);         // 40 g: first grid velocity >= 23.1
  EXPECT_DOUBLE_EQ(t[1].initiation_m_s, 15); // damage from half the threshold
  EXPECT_NEAR(t[1].energy_density_J_cm2, energy_density_J_cm2(40, 25, 8.636), 1e-12);
}

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("dermadyn_study_test_" + name);
}

TEST(StudyStore, RoundTripAndOneRowPerCase) {
  const std::filesystem::path file = temp("store.sqlite");
  std::filesystem::remove(file);
  const StudyDefinition d = small_study(Mode::threshold);
  {
    ResultsStore store(file);
    CaseResult r = synthetic({0, 40, 30});
    r.failure_time_ms = NAN;
    r.cycles = 1234;
    store.commit("baseline/m40g/v30ms", {"baseline", 40, 30, "setup: sam-impact\n", r, "t0"});
    EXPECT_THROW(store.commit("baseline/m40g/v30ms", {"baseline", 40, 30, "x", r, "t1"}),
                 std::runtime_error);
    store.save_study(d);
  }
  const ResultsStore again(file);
  const auto cases = again.cases();
  ASSERT_EQ(cases.size(), 1u);
  const StoredCase& c = cases.at("baseline/m40g/v30ms");
  EXPECT_TRUE(c.result.failed);
  EXPECT_TRUE(std::isnan(c.result.failure_time_ms));
  EXPECT_EQ(c.result.cycles, 1234);
  EXPECT_EQ(c.worker, "t0");
  const StudyDefinition back = again.study();
  EXPECT_EQ(back.masses_g, d.masses_g);
  EXPECT_EQ(back.mode, Mode::threshold);
  EXPECT_EQ(back.configurations[0].case_keys, d.configurations[0].case_keys);
  EXPECT_EQ(back.search, SearchMethod::bisection);
  StudyDefinition secant = d;
  secant.search = SearchMethod::secant;
  ResultsStore(file).save_study(secant);
  EXPECT_EQ(ResultsStore(file).study().search, SearchMethod::secant);
  // A store from before the secant search has no key: its searches were bisections.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.string().c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "UPDATE study SET definition_json = "
                         "json_remove(definition_json, '$.threshold_search')",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  EXPECT_EQ(ResultsStore(file).study().search, SearchMethod::bisection);
  std::filesystem::remove(file);
}

TEST(StudyStore, EveryFieldRoundTripsUnderItsColumnsName) {
  const std::filesystem::path file = temp("fields.sqlite");
  std::filesystem::remove(file);
  CaseResult r;
  r.ok = false;
  r.message = "m";
  r.end = "e";
  r.failed = true;
  r.max_damage = 0.1;
  r.failure_time_ms = 0.2;
  r.max_skin_displacement_mm = 0.3;
  r.edge_max_stretch = 0.4;
  r.peak_force_N = 0.5;
  r.impactor_rebound_m_s = 0.6;
  r.hourglass_to_internal = 0.7;
  r.energy_balance_error = 0.8;
  r.cycles = 9;
  r.elements = 10;
  r.wall_s = 1.1;
  {
    ResultsStore store(file);
    store.commit("c", {"conf", 1.2, 1.3, "yaml", r, "w"});
  }
  const StoredCase c = ResultsStore(file).cases().at("c");
  EXPECT_EQ(c.configuration, "conf");
  EXPECT_EQ(c.mass_g, 1.2);
  EXPECT_EQ(c.velocity_m_s, 1.3);
  EXPECT_EQ(c.case_yaml, "yaml");
  EXPECT_EQ(c.worker, "w");
  const CaseResult& b = c.result;
  EXPECT_FALSE(b.ok);
  EXPECT_EQ(b.message, "m");
  EXPECT_EQ(b.end, "e");
  EXPECT_TRUE(b.failed);
  EXPECT_EQ(b.max_damage, 0.1);
  EXPECT_EQ(b.failure_time_ms, 0.2);
  EXPECT_EQ(b.max_skin_displacement_mm, 0.3);
  EXPECT_EQ(b.edge_max_stretch, 0.4);
  EXPECT_EQ(b.peak_force_N, 0.5);
  EXPECT_EQ(b.impactor_rebound_m_s, 0.6);
  EXPECT_EQ(b.hourglass_to_internal, 0.7);
  EXPECT_EQ(b.energy_balance_error, 0.8);
  EXPECT_EQ(b.cycles, 9);
  EXPECT_EQ(b.elements, 10);
  EXPECT_EQ(b.wall_s, 1.1);
  // The on-disk columns are a contract (report and users' own SQL read them by name).
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT name, type, \"notnull\" FROM pragma_table_info('cases')",
                               -1, &q, nullptr),
            SQLITE_OK);
  std::vector<std::string> columns;
  while (sqlite3_step(q) == SQLITE_ROW) {
    columns.push_back(fmt::format("{} {}{}",
                                  reinterpret_cast<const char*>(sqlite3_column_text(q, 0)),
                                  reinterpret_cast<const char*>(sqlite3_column_text(q, 1)),
                                  sqlite3_column_int(q, 2) ? "!" : ""));
  }
  sqlite3_finalize(q);
  sqlite3_close(db);
  EXPECT_EQ(columns, (std::vector<std::string>{"id TEXT",
                                               "configuration TEXT!",
                                               "mass_g REAL!",
                                               "velocity_m_s REAL!",
                                               "case_yaml TEXT!",
                                               "ok INTEGER!",
                                               "message TEXT!",
                                               "end_reason TEXT!",
                                               "failed INTEGER!",
                                               "max_damage REAL",
                                               "failure_time_ms REAL",
                                               "max_skin_displacement_mm REAL",
                                               "edge_max_stretch REAL",
                                               "peak_force_N REAL",
                                               "impactor_rebound_m_s REAL",
                                               "hourglass_to_internal REAL",
                                               "energy_balance_error REAL",
                                               "cycles INTEGER!",
                                               "elements INTEGER!",
                                               "wall_s REAL!",
                                               "worker TEXT!",
                                               "finished_utc TEXT!"}));
  std::filesystem::remove(file);
}

TEST(StudyStore, AnErrorIsReplacedByItsRetryAndAResultIsNot) {
  const std::filesystem::path file = temp("retry.sqlite");
  std::filesystem::remove(file);
  const StudyDefinition d = small_study(Mode::matrix);
  ResultsStore store(file);
  CaseResult error;
  error.ok = false;
  error.end = kErrorEnd;
  error.message = "std::bad_alloc";
  store.commit("baseline/m1g/v5ms", {"baseline", 1, 5, "x", error, "t0"});
  const CaseResult good = synthetic({0, 1, 5});
  store.commit("baseline/m1g/v5ms", {"baseline", 1, 5, "x", good, "t1"}); // the retry
  EXPECT_EQ(store.cases().at("baseline/m1g/v5ms").worker, "t1");
  EXPECT_THROW(store.commit("baseline/m1g/v5ms", {"baseline", 1, 5, "x", good, "t2"}),
               std::runtime_error);
  // A resumed study runs an error again, and not a numerical failure.
  CaseResult numerical;
  numerical.ok = false;
  numerical.end = "failed";
  store.commit("baseline/m1g/v10ms", {"baseline", 1, 10, "x", numerical, "t0"});
  store.commit("baseline/m1g/v15ms", {"baseline", 1, 15, "x", error, "t0"});
  std::ostringstream progress;
  Coordinator coordinator(d, store, progress);
  std::set<std::string> handed;
  while (const std::optional<Task> t = coordinator.take()) {
    handed.insert(t->id);
  }
  EXPECT_EQ(handed.count("baseline/m1g/v15ms"), 1u);
  EXPECT_EQ(handed.count("baseline/m1g/v10ms"), 0u);
  EXPECT_EQ(handed.count("baseline/m1g/v5ms"), 0u);
  EXPECT_EQ(coordinator.cases_from_store(), 2);
  std::filesystem::remove(file);
}

TEST(StudyStore, ADamagedStudyDefinitionIsAClearError) {
  // fuzz/fuzz_store's finding: a definition that is not the JSON dermadyn writes escaped as a
  // JSON library exception.
  const std::filesystem::path file = temp("definition.sqlite");
  std::filesystem::remove(file);
  ResultsStore store(file);
  store.save_study(small_study(Mode::matrix));
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "UPDATE study SET definition_json = '{\"mode\": 3'", nullptr,
                           nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
  }
  try {
    (void)store.study();
    ADD_FAILURE() << "a damaged definition was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the stored study definition is damaged"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(file);
}

TEST(StudyStore, ADamagedStoreIsRefusedOnOpen) {
  const std::filesystem::path file = temp("torn.sqlite");
  std::filesystem::remove(file);
  {
    ResultsStore store(file);
    const std::string text(3000, 'k'); // a page or so a case
    for (int v = 1; v <= 40; ++v) {
      store.commit(fmt::format("baseline/m1g/v{}ms", v),
                   {"baseline", 1, double(v), text, synthetic({0, 1, double(v)}), "t0"});
    }
  }
  ASSERT_GT(std::filesystem::file_size(file), 16u * 4096u);
  { // a torn page: 4 KB of zeros in the middle of the file
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(8 * 4096);
    const std::string zeros(4096, '\0');
    f.write(zeros.data(), std::streamsize(zeros.size()));
  }
  try {
    const ResultsStore damaged(file);
    ADD_FAILURE() << "a torn store was opened";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the results store is damaged"), std::string::npos)
        << e.what();
    // Which cases: some named (the torn page held a few of the 40), not all.
    const std::string what = e.what();
    const auto at = what.find("cases that do not read whole: ");
    ASSERT_NE(at, std::string::npos) << what;
    const std::string list = what.substr(at, what.find("; restore") - at);
    EXPECT_NE(list.find("baseline/m1g/v"), std::string::npos) << what;
    EXPECT_LT(std::count(list.begin(), list.end(), ','), 20) << what;
  }
  std::filesystem::remove(file);
}

TEST(StudyFile, NewStudyReadsBack) {
  const std::filesystem::path file = temp("all.yaml");
  std::ofstream(file) << study_yaml({{"configurations", "all"}, {"mesh_size_mm", "3"}});
  const StudyDefinition s = read_study(file.string());
  EXPECT_EQ(s.configurations.size(), 6u);
  EXPECT_EQ(s.mode, Mode::threshold);
  EXPECT_EQ(s.masses_g, source_masses_g());
  EXPECT_EQ(s.velocities_m_s().size(), 30u);
  EXPECT_DOUBLE_EQ(s.configurations[0].impactor_radius_mm, 8.636);
  EXPECT_NE(case_file_text(s, {5, 40, 35}).find("region: rectus-abdominis"), std::string::npos);
  EXPECT_NE(case_file_text(s, {5, 40, 35}).find("mesh_size_mm: 3"), std::string::npos);
  EXPECT_NE(case_file_text(s, {5, 40, 35}).find("velocity_m_s: 35"), std::string::npos);
  EXPECT_EQ(s.search, SearchMethod::secant);
  std::ofstream(file) << study_yaml({{"threshold_search", "bisection"}});
  EXPECT_EQ(read_study(file.string()).search, SearchMethod::bisection);
  EXPECT_THROW((void)study_yaml({{"threshold_search", "golden"}}), io::InputError);
  std::filesystem::remove(file);
}

TEST(StudyFile, RefusesWithLineAndKey) {
  const std::filesystem::path file = temp("bad.yaml");
  const auto refuses = [&](const std::string& text, int line, const std::string& key) {
    std::ofstream(file) << text;
    try {
      (void)read_study(file.string());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const io::InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  const std::string head = "mode: matrix\nmasses_g: [1]\nvelocity_min_m_s: 5\nvelocity_max_m_s: "
                           "10\nvelocity_step_m_s: 5\nthreshold_tolerance_m_s: 1\n";
  refuses(head + "configurations:\n  - name: a\n    friction: -1\n", 9,
          "configurations[0].friction");
  refuses(head + "configurations:\n  - name: a b\n", 8, "configurations[0].name");
  refuses(head + "configurations: []\n", 7, "configurations");
  refuses(head + "case: 3\nconfigurations:\n  - name: a\n", 7, "case");
  refuses("mode: sweep\n" + head.substr(13) + "configurations:\n  - name: a\n", 1, "mode");
  refuses(head + "threshold_search: newton\nconfigurations:\n  - name: a\n", 7, "threshold_search");
  const std::string one = "configurations:\n  - name: a\n";
  std::string fine = head;
  fine.replace(fine.find("tolerance_m_s: 1"), 16, "tolerance_m_s: 1e-12");
  refuses(fine + one, 6, "threshold_tolerance_m_s");
  std::string dense = head;
  dense.replace(dense.find("step_m_s: 5"), 11, "step_m_s: 1e-9");
  refuses(dense + one, 5, "velocity_step_m_s");
  std::filesystem::remove(file);
}

} // namespace
} // namespace dermadyn::study
