#pragma once
/// @file muscle_fit.hpp
/// Inverse-FE calibration of a one-term QLV-Ogden muscle (`ogden-prony`), the source's way
/// (ch. 7, reference data `sub_system.muscle_note`): the material point must give
/// `target_stress_MPa` true stress at `compression` under uniaxial compression at a constant
/// engineering rate `rate_per_s` (Balaraman et al. 2006: 0.06 MPa at 50 %, 183 /s), and the
/// sam-relaxation set-up a peak force of `target_peak_force_N` (about 500 N).
///
/// The material-point stress is homogeneous of degree one in mu (Ogden, Prony and the
/// decoupled bulk modulus all scale with it), so the point target is met exactly by scaling
/// the mu's, and the FE peak force becomes a function of one shape variable, solved by
/// bracketing and the Illinois variant of regula falsi, one relaxation run (the ramp and a short
/// hold) per evaluation. Two forms:
/// - `one_term`: sigma = mu (lam^a - lam^(-a/2)); the variable is alpha (the earlier form: its
///   peak force hardly moves with alpha).
/// - `stiffening` (the source's "sudden stress increment beyond 50 %"): the start set's first
///   term (alpha kept) plus a second term of negative exponent `stiffening_alpha` with
///   mu_2 alpha_2 > 0, so that each term is Drucker-stable on its own; the variable is the
///   share of the point-target stress the second term carries at the target compression
///   (searched on a log scale). A steep negative exponent is negligible below the target
///   compression and rises as (lam_target / lam)^|alpha_2| past it.
/// Both targets are met together: the point stress exactly, the peak force to the tolerance;
/// no weighting between them is needed. The Prony series, Poisson ratio, density and
/// volumetric form of the start set are kept.

#include "material/ogden_prony.hpp"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace dermadyn::calibrate {

enum class MuscleForm { one_term, stiffening };

struct MuscleFitSpec {
  std::string case_file; ///< a sam-relaxation case; its muscle_material is replaced
  material::OgdenPronyParameters start;
  double target_stress_MPa = 0.06; ///< magnitude of the true (compressive) stress
  double compression = 0.5;        ///< 1 - stretch at the target
  double rate_per_s = 183.0;       ///< engineering strain rate
  double target_peak_force_N = 500.0;
  MuscleForm form = MuscleForm::one_term;
  double alpha_lo = 2.0; ///< one_term: bounds of alpha
  double alpha_hi = 20.0;
  double stiffening_alpha = -20.0; ///< stiffening: exponent of the second term (< 0)
  double share_lo = 1e-3;          ///< stiffening: bounds of the second term's share
  double share_hi = 0.1;
  double tolerance = 0.02; ///< relative, on the peak force
  /// Hold after the ramp in every evaluation, ms: the filtered peak must not rest on the
  /// record's last sample (a zero-phase filter keeps the end value, the unfiltered force).
  double hold_ms = 1.0;
  int max_runs = 12;
  std::filesystem::path work_dir; ///< run_<k>/ per FE evaluation
  int threads = 0;
};

struct MuscleFitRun {
  double alpha;   ///< one_term: the exponent; stiffening: the first term's (kept)
  double mu_MPa;  ///< the first term's modulus
  double share;   ///< stiffening: the second term's share of the point stress (0 for one_term)
  double mu2_MPa; ///< stiffening: the second term's modulus (0 for one_term)
  double point_stress_MPa; ///< true stress at the target compression (negative)
  double peak_force_N;     ///< of the intact block (before any skin erosion)
  bool skin_failed;        ///< a skin element eroded during the evaluation
  double wall_s;
};

struct MuscleFitResult {
  material::OgdenPronyParameters parameters; ///< the best run's
  std::vector<MuscleFitRun> runs;
  std::size_t best = 0;   ///< index of the run nearest the target peak force
  bool bracketed = false; ///< the target lies between the peak forces at the variable's bounds
  bool converged = false; ///< the best run is within tolerance of the target
};

/// True stress (MPa, negative in compression) of `p` at `compression` under uniaxial
/// compression at engineering rate `rate_per_s`, lateral stress zero.
[[nodiscard]] double point_compression_stress(const material::OgdenPronyParameters& p,
                                              double compression, double rate_per_s);

/// `p` with its one Ogden term's alpha set and mu scaled to meet the point target.
[[nodiscard]] material::OgdenPronyParameters
scaled_to_point(material::OgdenPronyParameters p, double alpha, const MuscleFitSpec& spec);

/// `p` (its first Ogden term kept) with a second term of exponent `alpha2` < 0 carrying `share`
/// of the point stress at the spec's target, both moduli scaled so that the point target is met.
[[nodiscard]] material::OgdenPronyParameters stiffened_to_point(material::OgdenPronyParameters p,
                                                                double alpha2, double share,
                                                                const MuscleFitSpec& spec);

/// Throws std::invalid_argument for a one_term start set without exactly one Ogden term (a
/// stiffening start set needs at least one: its first is kept), a case that is not
/// sam-relaxation, or bounds that are not 0 < lo < hi (stiffening: alpha2 < 0, share in (0, 1)).
[[nodiscard]] MuscleFitResult fit_muscle(const MuscleFitSpec& spec, std::ostream& progress);

} // namespace dermadyn::calibrate
