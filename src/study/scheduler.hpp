#pragma once
/// @file scheduler.hpp
/// Which case runs next. Matrix mode hands out every case once; threshold mode runs, per
/// (configuration, mass), the upper matrix bound and then narrows the bracket between the
/// highest velocity that did not fail and the lowest one that did, down to the tolerance, by
/// the study's SearchMethod (secant or bisection); the lower bound stands in as "does not
/// fail" and is run only if the search ends next to it. A worker that no search needs runs a
/// velocity a search may want next (ThresholdSearch::speculative), so the last searches do
/// not run one case at a time; the analyses read only each search's path, so the results do
/// not depend on the number of workers. The decisions are a pure function of the results so
/// far, so a resumed study replays the finished cases from the store and continues exactly
/// where it stopped. Not thread-safe: the runner's coordinator guards it.

#include "study/study.hpp"

#include <functional>
#include <map>
#include <optional>
#include <set>

namespace dermadyn::study {

using ResultLookup = std::function<const CaseResult*(const CaseSpec&)>;

/// State of one threshold search, from the results known so far.
struct ThresholdSearch {
  std::vector<double> wanted; ///< velocities to run before the search can go on (empty: done)
  /// Highest velocity known not to fail (NaN: none). While the search runs, the lower bound
  /// stands in until a midpoint does not fail or the search ends next to it and runs it.
  double lo_m_s;
  double hi_m_s;      ///< lowest velocity known to fail (NaN: none)
  bool error = false; ///< a run of the search stopped on a numerical failure
  /// The velocities whose results the search has used: the upper bound, each step, then the
  /// lower bound if it was needed.
  std::vector<double> path;
  /// While a velocity is wanted: those the search may want next, whichever way the pending
  /// ones come out, nearest first (up to kSpeculativeCases). For a bisection they are exact;
  /// the secant's depend on the pending runs' damage, taken as its estimate predicts. Running
  /// them on workers that would otherwise wait does not change the search: it asks for the
  /// velocities it asks for and finds some already run.
  std::vector<double> speculative;
};

/// The most speculative velocities one search offers at a time (two levels of outcomes).
inline constexpr std::size_t kSpeculativeCases = 6;

/// The search of the study's SearchMethod.
[[nodiscard]] ThresholdSearch search(const StudyDefinition& study, int configuration, double mass_g,
                                     const ResultLookup& lookup);
/// SearchMethod::bisection.
[[nodiscard]] ThresholdSearch bisect(const StudyDefinition& study, int configuration, double mass_g,
                                     const ResultLookup& lookup);
/// SearchMethod::secant.
[[nodiscard]] ThresholdSearch secant_search(const StudyDefinition& study, int configuration,
                                            double mass_g, const ResultLookup& lookup);
/// The secant's next velocity in the bracket (lo, hi), both ends known, from its estimate of
/// the threshold (NaN: none); `widths` the bracket's widths after each step so far, the first
/// being before any. Exposed for its tests.
[[nodiscard]] double secant_step(const StudyDefinition& study, double lo, double hi,
                                 double estimate, const std::vector<double>& widths);

/// A matrix case's expected run time, up to a factor common to the study, for the order in
/// which the cases are handed out: the configuration's wall time per simulated ms
/// (`seconds_per_ms`, ConfigurationCost) times the impact's duration, which for a Hertzian
/// contact of mass m at velocity v scales as m^(2/5) v^(-1/5) (Johnson 1985, eq. 11.24). A case
/// that fails ends sooner; the order only needs the long ones first.
[[nodiscard]] double expected_case_cost(double seconds_per_ms, double mass_g, double velocity_m_s);

class Scheduler {
public:
  /// `known`: results already in the store, by case id (they are never handed out again).
  /// `seconds_per_ms`: each configuration's wall time per simulated ms (ConfigurationCost), by
  /// which matrix mode hands out the longest expected cases of all configurations first
  /// (longest processing time first: the last cases are short, so no worker waits long at the
  /// end); empty: every configuration the same.
  Scheduler(const StudyDefinition& study, std::map<std::string, CaseResult> known,
            std::vector<double> seconds_per_ms = {});

  /// The next case to start, or nullopt when none can start now (every open search waits on
  /// a case in flight) or the study is finished.
  [[nodiscard]] std::optional<CaseSpec> next();
  void record(const CaseSpec& c, const CaseResult& r);
  [[nodiscard]] bool finished() const;
  [[nodiscard]] const std::map<std::string, CaseResult>& results() const { return results_; }
  /// Cases this study will run in all: exact for a matrix, the most a search can need in
  /// threshold mode (for progress and ETA).
  [[nodiscard]] int planned() const;
  /// expected_case_cost of case c with its configuration's cost.
  [[nodiscard]] double expected_cost(const CaseSpec& c) const;
  /// The expected cost of the cases still to run or in flight (a matrix; threshold mode: NaN,
  /// its cases not known ahead).
  [[nodiscard]] double expected_cost_left() const;

private:
  [[nodiscard]] const CaseResult* find(const CaseSpec& c) const;
  /// The cases the study still needs, from the results so far, then the speculative ones:
  /// recomputed (every bisection replayed) only after record() changed them, not on every
  /// poll of next() or finished().
  [[nodiscard]] const std::vector<CaseSpec>& wanted() const;
  mutable std::size_t needed_ = 0; ///< wanted()'s first entries that are not speculative

  const StudyDefinition& study_; // not owned; outlives the scheduler
  std::map<std::string, CaseResult> results_;
  std::vector<double> seconds_per_ms_; ///< per configuration (empty: all the same)
  std::set<std::string> in_flight_;
  mutable std::optional<std::vector<CaseSpec>> wanted_; ///< cache of wanted()
};

} // namespace dermadyn::study
