#pragma once
/// @file muscle_fit.hpp
/// Inverse-FE calibration of a one-term QLV-Ogden muscle (`ogden-prony`), the source's way
/// (ch. 7, reference data `sub_system.muscle_note`): the material point must give
/// `target_stress_MPa` true stress at `compression` under uniaxial compression at a constant
/// engineering rate `rate_per_s` (Balaraman et al. 2006: 0.06 MPa at 50 %, 183 /s), and the
/// sam-relaxation set-up a peak force of `target_peak_force_N` (about 500 N).
///
/// The material-point stress is homogeneous of degree one in mu (Ogden, Prony and the
/// decoupled bulk modulus all scale with it), so for every exponent alpha the point target
/// fixes mu(alpha) = target / sigma(alpha, mu = 1) exactly. The FE peak force is then a
/// function of alpha alone, solved by bracketing and the Illinois variant of regula falsi,
/// one relaxation run (ramp only) per evaluation. The Prony series, Poisson ratio, density and
/// volumetric form of the start set are kept.

#include "material/ogden_prony.hpp"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace dermadyn::fit {

struct MuscleFitSpec {
  std::string case_file; ///< a sam-relaxation case; its muscle_material is replaced
  material::OgdenPronyParameters start;
  double target_stress_MPa = 0.06; ///< magnitude of the true (compressive) stress
  double compression = 0.5;        ///< 1 - stretch at the target
  double rate_per_s = 183.0;       ///< engineering strain rate
  double target_peak_force_N = 500.0;
  double alpha_lo = 2.0;
  double alpha_hi = 20.0;
  double tolerance = 0.02; ///< relative, on the peak force
  int max_runs = 12;
  std::filesystem::path work_dir; ///< run_<k>/ per FE evaluation
  int threads = 0;
};

struct MuscleFitRun {
  double alpha;
  double mu_MPa;
  double point_stress_MPa; ///< true stress at the target compression (negative)
  double peak_force_N;
  double wall_s;
};

struct MuscleFitResult {
  material::OgdenPronyParameters parameters; ///< the best run's
  std::vector<MuscleFitRun> runs;
  std::size_t best = 0;   ///< index of the run nearest the target peak force
  bool bracketed = false; ///< the target lies between the peak forces at alpha_lo and alpha_hi
  bool converged = false; ///< the best run is within tolerance of the target
};

/// True stress (MPa, negative in compression) of `p` at `compression` under uniaxial
/// compression at engineering rate `rate_per_s`, lateral stress zero.
[[nodiscard]] double point_compression_stress(const material::OgdenPronyParameters& p,
                                              double compression, double rate_per_s);

/// `p` with its one Ogden term's alpha set and mu scaled to meet the point target.
[[nodiscard]] material::OgdenPronyParameters
scaled_to_point(material::OgdenPronyParameters p, double alpha, const MuscleFitSpec& spec);

/// Throws std::invalid_argument for a start set without exactly one Ogden term, a case that is
/// not sam-relaxation, or bounds that are not 0 < alpha_lo < alpha_hi.
[[nodiscard]] MuscleFitResult fit_muscle(const MuscleFitSpec& spec, std::ostream& progress);

} // namespace dermadyn::fit
