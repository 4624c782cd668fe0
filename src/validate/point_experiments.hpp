#pragma once
/// @file point_experiments.hpp
/// The material-point experiments of the scoreboard: dynamic tension at 1, 75 and 180 /s
/// against table 4 (UTS, stretch at UTS, failure stretch, parallel and perpendicular), the
/// N-RMSE of dermadyn's curve against the source's fitted curve, and the four step-holds of
/// the stress-relaxation series (relaxed fraction per hold).

#include "material/material.hpp"
#include "validate/scoreboard.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace dermadyn::validate {

/// The source's fitted curve for a qlv-ogden-damage set: its Ogden terms in the incompressible
/// uniaxial form sigma_e = sum mu_j (lam^a_j - lam^(-a_j/2)) (table 9), the Prony series on
/// sigma_e by the exact exponential recurrence for a piecewise-linear sigma_e, times (1 - D(lam)),
/// at a constant engineering rate from lam = 1 to the failure stretch: true stress (MPa)
/// against stretch, `steps` points. The source's 1-D formulation, computed independently of
/// material/ (a check of the 3-D law as well as a scoreboard reference).
[[nodiscard]] std::vector<std::pair<double, double>>
source_tension_curve(const material::QlvOgdenDamageParameters& p, double rate_per_s,
                     int steps = 4000);

/// Tension rows at 1, 75 and 180 /s (and the curves as `DIR/tension_<rate>.csv`).
[[nodiscard]] std::vector<Row> tension_rows(const material::Material& m, const std::string& label,
                                            const std::filesystem::path& dir);

/// Relaxation rows: the relaxed fraction of each step-hold (and DIR/relaxation.csv).
[[nodiscard]] std::vector<Row> relaxation_rows(const material::Material& m,
                                               const std::string& label,
                                               const std::filesystem::path& dir);

} // namespace dermadyn::validate
