#pragma once
/// @file search_bracket.hpp
/// What the threshold searches (scheduler.cpp's bisection, secant_search.cpp's secant) share:
/// when a bracket is closed, and the end at the lower bound. Internal to study/.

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

/// A search whose bracket closed with the lower bound still standing in (every step failed):
/// runs the lower bound, which fails or does not.
inline void end_at_lower_bound(const StudyDefinition& study, const VelocityLookup& at,
                               ThresholdSearch& b) {
  const double v_min = study.velocity_min_m_s;
  if (b.lo_m_s != v_min) {
    return;
  }
  const CaseResult* bottom = at(v_min);
  if (!bottom) {
    b.wanted.push_back(v_min);
    return;
  }
  b.path.push_back(v_min);
  if (!bottom->ok) {
    b.error = true;
  } else if (bottom->failed) {
    b.hi_m_s = v_min; // fails at the lowest velocity already
    b.lo_m_s = NAN;
  }
}

} // namespace dermadyn::study
