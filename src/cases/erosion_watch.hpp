#pragma once
/// @file erosion_watch.hpp
/// How close a run that ends at the first erosion is to it, for the progress line: the ETA
/// counts to the end time, but such a run ends when the largest stretch of an eroding block
/// reaches its law's failure stretch (issue 29: a dogbone's ETA counted to the end stretch).

#include "solver/explicit_solver.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace dermadyn::cases {

/// The eroding blocks (a QLV-Ogden-damage law with erosion on) of a model: their smallest
/// failure stretch and the element ranges they hold, in the solver's block order.
struct ErosionWatch {
  double failure_stretch = INFINITY;
  std::vector<std::pair<std::size_t, std::size_t>> ranges; ///< [first, last) elements
};

[[nodiscard]] ErosionWatch erosion_watch(const solver::Model& model);

/// " (or sooner: largest stretch 1.388 of the 1.61 that erodes)" for the element nearest its
/// erosion stretch (ExplicitSolver::erosion_stretch, which a size regularisation makes the
/// element's own); empty when the run does not end at an erosion or nothing in it erodes.
[[nodiscard]] std::string erosion_progress(const ErosionWatch& watch,
                                           const solver::ExplicitSolver& solver,
                                           bool ends_at_erosion);

} // namespace dermadyn::cases
