#pragma once
/// @file specimens.hpp
/// Several specimens to one parameter set, as the source built table 9's three sets: the
/// specimens' corridor (its mean, and its upper and lower bounds, each fitted to give the
/// average, upper- and lower-bound sets), and a bootstrap over specimens for the intervals.

#include "fit/lab_curve.hpp"
#include "fit/qlv_fit.hpp"

#include <cstdint>
#include <vector>

namespace dermadyn::fit {

/// The mean curve of a family of specimens and its bounds, as curves the fit replays.
struct SpecimenCorridor {
  LabCurve average;
  LabCurve upper; ///< the stiffer bound
  LabCurve lower;
};

/// Relaxation curves (one protocol, so aligned in time): at the first curve's times up to the
/// shortest curve's end, the mean stretch and the mean true stress, the bounds the mean stress
/// +- its sample SD. Throws std::invalid_argument for no curves or curves of two stress
/// measures (so do the others).
[[nodiscard]] SpecimenCorridor relaxation_corridor(const std::vector<LabCurve>& curves);

/// Tension curves: the arc-length corridor of (stretch, true stress) with the UTS as pivot
/// (data::arc_length_corridor, the source's ch. 3), `points_per_part` points before and after
/// the UTS, time carried along. upper = (mean stretch - SD, mean stress + SD). Throws
/// std::invalid_argument for no curves.
[[nodiscard]] SpecimenCorridor tension_corridor(const std::vector<LabCurve>& curves,
                                                std::size_t points_per_part = 200);

/// How n specimens make one fit: all their curves at once, each curve of a family with equal
/// weight, or the corridor's mean curve of each family.
enum class Combine { all, corridor_mean };

/// The fit to n specimens under `combine` (fit_qlv on the curves, or on the two corridors'
/// means).
[[nodiscard]] QlvFit fit_specimens(const std::vector<LabCurve>& relaxation,
                                   const std::vector<LabCurve>& tension,
                                   const QlvFitOptions& options, Combine combine);

/// Intervals by a bootstrap over specimens: `resamples` refits, each to curves drawn with
/// replacement within each family (seeded mt19937_64, the draws made before any refit, so the
/// answer does not depend on the thread count), each refit fit_specimens under `combine`, a
/// local search from `fit`'s minimum; a refit that fails is left out. Throws std::invalid_argument
/// for fewer than 3 curves in either family or fewer than 10 resamples.
[[nodiscard]] Uncertainty bootstrap_qlv(const std::vector<LabCurve>& relaxation,
                                        const std::vector<LabCurve>& tension,
                                        const QlvFitOptions& options, const QlvFit& fit,
                                        int resamples, std::uint64_t seed, Combine combine);

} // namespace dermadyn::fit
