#pragma once
/// @file search_bracket.hpp
/// What the threshold searches (scheduler.cpp's bisection, secant_search.cpp's secant) share:
/// when a bracket is closed, taking a step, the start at the upper bound and the end at the
/// lower bound. Internal to study/.

#include "study/scheduler.hpp"

#include <cmath>
#include <functional>

namespace dermadyn::study {

using VelocityLookup = std::function<const CaseResult*(double)>;

/// Whether a bracket (lo, hi) is still wider than the tolerance: the search and its speculation
/// must agree on it, or the speculative velocities would not be the ones the search asks for.
/// A bracket whose midpoint rounds onto an end (adjacent doubles) is closed whatever the
/// tolerance: its midpoint is already a known velocity, and asking for it again would never end.
inline bool still_open(const StudyDefinition& study, double lo, double hi) {
  const double mid = 0.5 * (lo + hi);
  return hi - lo > study.tolerance_m_s * (1.0 + 1e-12) && lo < mid && mid < hi;
}

/// The search's step at v: its result, now on the path; nullptr where the search cannot go
/// on there: v has not run yet (it is then wanted) or it stopped on a numerical failure
/// (b.error).
inline const CaseResult* step_at(const VelocityLookup& at, double v, ThresholdSearch& b) {
  const CaseResult* r = at(v);
  if (!r) {
    b.wanted.push_back(v);
    return nullptr;
  }
  b.path.push_back(v);
  if (!r->ok) {
    b.error = true;
    return nullptr;
  }
  return r;
}

/// The upper bound first: a case that fails is short (it ends at the erosion), and it decides
/// whether there is a threshold in the range at all. Its result where it failed, the bracket
/// then (v_min, v_max): the lower bound stands in as the highest velocity that does not fail
/// and is run only if the search ends next to it (it is the slowest case of the search, no
/// erosion, so it runs until the impactor stops, and any step that does not fail makes it
/// redundant). nullptr where the search waits on the upper bound, stopped on it, or found no
/// failure within the bounds (lo = v_max).
inline const CaseResult* start_at_upper_bound(const StudyDefinition& study,
                                              const VelocityLookup& at, ThresholdSearch& b) {
  const double v_max = study.velocity_max_m_s;
  const CaseResult* top = step_at(at, v_max, b);
  if (top == nullptr) {
    return nullptr;
  }
  if (!top->failed) {
    b.lo_m_s = v_max;
    return nullptr;
  }
  b.hi_m_s = v_max;
  b.lo_m_s = study.velocity_min_m_s;
  return top;
}

/// A search whose bracket closed with the lower bound still standing in (every step failed):
/// runs the lower bound, which fails or does not.
inline void end_at_lower_bound(const StudyDefinition& study, const VelocityLookup& at,
                               ThresholdSearch& b) {
  const double v_min = study.velocity_min_m_s;
  if (b.lo_m_s != v_min) {
    return;
  }
  const CaseResult* bottom = step_at(at, v_min, b);
  if (bottom != nullptr && bottom->failed) {
    b.hi_m_s = v_min; // fails at the lowest velocity already
    b.lo_m_s = NAN;
  }
}

} // namespace dermadyn::study
