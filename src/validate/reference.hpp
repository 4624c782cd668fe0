#pragma once
/// @file reference.hpp
/// The published figures the scoreboard measures dermadyn against (the source dissertation's
/// experiments, reference data `skin_tension_experiments`, `dynamic_indentation`,
/// `sub_system`), with the source's own model figures where it published them. Values in the
/// program's units (MPa, mm, N); each carries the table or chapter it comes from.

#include <string>
#include <vector>

namespace dermadyn::validate {

/// A published mean and standard deviation over n specimens.
struct MeanSd {
  double mean;
  double sd;
  int n;
};

/// One rate and orientation of the dogbone tension series (ch. 3 table 4, engineering values).
struct TensionGroup {
  double rate_per_s;
  std::string orientation; ///< "parallel" or "perpendicular" to the Langer lines
  MeanSd uts_MPa;
  MeanSd stretch_at_uts;
  MeanSd failure_stretch;
};

/// Table 4's six groups: 1, 75, 180 /s, parallel then perpendicular.
[[nodiscard]] const std::vector<TensionGroup>& tension_groups();

/// The source's N-RMSE of its table-9 model against the experiment (ch. 5, average set), or a
/// negative value where it published none: 180 /s 3.08 % (with damage), 75 /s 5.72 %,
/// 1 /s 34.41 %.
[[nodiscard]] double source_tension_nrmse(double rate_per_s);

/// Stress relaxation (ch. 3): step-holds to 10, 15, 20, 30 % engineering strain at about 2 /s,
/// 60 s holds; 50-70 % of the stress relaxed in each hold. The source's SR fit N-RMSE: 20.90 %.
struct RelaxationReference {
  std::vector<double> stretches{1.10, 1.15, 1.20, 1.30};
  double rate_per_s = 2.0;
  double hold_ms = 60000.0;
  double relaxed_lo = 0.5;
  double relaxed_hi = 0.7;
  double source_fit_nrmse = 0.2090;
};

/// Dynamic indentation (ch. 4, 18 samples of 6 PMHS): failure force over thickness and the
/// contour tip's displacement at the frame before failure. The source's model (ch. 6) fell
/// outside the 1-SD box.
struct IndentationReference {
  MeanSd force_per_thickness_N_mm{415.0, 107.42, 18};
  MeanSd displacement_mm{28.77, 3.84, 18};
};

/// Sub-system tube test (ch. 7): peak force of the order of 500 N for the modelled sample at
/// 66 % travel; the scoreboard's band is +-75 N (issue 22's target).
struct TubeReference {
  double compression = 0.66;
  double peak_force_N = 500.0;
  double band_N = 75.0;
};

/// The source's model-size rule (ch. 7): the peak impactor force and the travel of a model of
/// twice the radius within this fraction; the edge stretch is reported against 1.05.
inline constexpr double edge_force_tolerance = 0.02;
inline constexpr double edge_stretch_limit = 1.05;

} // namespace dermadyn::validate
