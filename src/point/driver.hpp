#pragma once
/// @file driver.hpp
/// Material-point driver: runs a law through a loading path (point/path.hpp) with the
/// lateral condition of the path solved at every increment, as a lab test would load a
/// specimen (cf. serac's runUniaxial, MFront's MTest).

#include "material/material.hpp"
#include "point/path.hpp"

#include <optional>
#include <string>
#include <vector>

namespace dermadyn::point {

/// One output row. Stretch is axial; stresses are axial components.
struct PointRow {
  double time_ms;
  double stretch;
  double true_stress_MPa;
  double eng_stress_MPa; ///< axial force over original area: sigma_11 lambda_2 lambda_3
  double damage;
  double max_stretch;
  bool failed;
  double lateral_stretch; ///< lambda_2 (uniaxial) or lambda_3 (equibiaxial)
  double J;
  bool drucker_stable;
  double lateral_stress_MPa; ///< residual of the solved lateral condition (0 when fixed)
  double wave_speed_mm_per_ms;
  double normal_stretch; ///< stretch along the skin's normal: lambda_3 in plane, axial through it
};

/// Engineering ultimate strength and failure of a tension path.
struct TensionSummary {
  double uts_eng_MPa;
  double stretch_at_uts;
  std::optional<double> failure_stretch;
  std::optional<double> failure_time_ms;
};

/// A finished or stopped run: the rows computed so far, and why it stopped early if it did.
struct PointRun {
  std::vector<PointRow> rows;
  TensionSummary summary;
  /// Empty when the path ran to its end (or to failure with erosion on).
  std::string error;
  /// The failure stretch was reached with erosion on: the path ends at that row.
  bool eroded = false;
  /// Axial stretch of the first row that is not Drucker-stable (the response is unreliable
  /// from there on); nullopt when every row is stable.
  std::optional<double> first_unstable_stretch;
};

/// Runs `material` through a validated `options` path. Never throws for a path the law cannot
/// follow: the run stops and `error` says where and why (e.g. no lateral stretch zeroes the
/// lateral stress, det F <= 0), keeping the rows so far.
[[nodiscard]] PointRun run(const material::Material& material, const PathOptions& options);

/// Runs `material` through a prescribed history of the axial stretch (a lab curve's time_ms and
/// stretch columns, from t = 0 at stretch 1) with the `lateral` condition, in the skin's plane:
/// linear between the
/// points, each ramp split into increments of at most `max_stretch_increment`. Returns one row
/// per point reached (fewer when the run stops: `error` or erosion, as for run(); the rows of
/// a ramp it stopped inside are dropped). Throws
/// std::invalid_argument for lists of unequal length, a history that does not start at
/// (0, 1), times that do not increase or a non-positive stretch.
[[nodiscard]] PointRun run_history(const material::Material& material, Lateral lateral,
                                   const std::vector<double>& time_ms,
                                   const std::vector<double>& stretch,
                                   double max_stretch_increment = 0.002);

/// The warning printed when some rows are not Drucker-stable; empty when all are.
[[nodiscard]] std::string stability_warning(const material::Material& material,
                                            const PointRun& run);

/// The one-line summary printed for tension paths.
[[nodiscard]] std::string summary_line(const material::Material& material,
                                       const PathOptions& options, const PointRun& run);

} // namespace dermadyn::point
