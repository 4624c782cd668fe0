#include "material/law_lanes.hpp"

#include <algorithm>
#include <cmath>

namespace dermadyn::material {

using tensor::kLanes;
using tensor::LaneMatrix;
using tensor::Lanes;

namespace {

/// J = det F and C = F^T F of every lane; false if a lane is inverted or non-finite.
bool stretch_tensor(const LaneMatrix& F, Lanes& J, tensor::LaneSymmetric& C) {
  int outside = 0;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const auto f = [&F, l](int i, int j) { return F[static_cast<std::size_t>(3 * i + j)][l]; };
    J[l] = f(0, 0) * (f(1, 1) * f(2, 2) - f(1, 2) * f(2, 1)) -
           f(0, 1) * (f(1, 0) * f(2, 2) - f(1, 2) * f(2, 0)) +
           f(0, 2) * (f(1, 0) * f(2, 1) - f(1, 1) * f(2, 0));
#pragma GCC unroll 24
    for (int i = 0; i < 3; ++i) {
#pragma GCC unroll 24
      for (int j = i; j < 3; ++j) {
        C[kVoigtIndex[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]][l] =
            f(0, i) * f(0, j) + f(1, i) * f(1, j) + f(2, i) * f(2, j);
      }
    }
    outside += J[l] > 0.0 && J[l] < 1.0e300 ? 0 : 1;
  }
  return outside == 0;
}

/// ln lambda_k, ln J and R = F U^-1 (U^-1 = sum_k N_k N_k^T / lambda_k) from the
/// eigen-decomposition in k; false if a squared stretch is not positive.
bool finish_kinematics(const LaneMatrix& F, LaneKinematics& k) {
  int outside = 0;
  const std::array<Lanes, 3>& c = k.c;
  const LaneMatrix& N = k.N;
  std::array<Lanes, 3>& log_stretch = k.log_stretch;
  Lanes& log_J = k.log_J;
  LaneMatrix& R = k.R;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    std::array<double, 3> inverse_stretch;
#pragma GCC unroll 24
    for (std::size_t a = 0; a < 3; ++a) {
      outside += c[a][l] > 1.0e-300 ? 0 : 1;
      log_stretch[a][l] = 0.5 * tensor::log_in_range(std::max(c[a][l], 1.0e-300));
      inverse_stretch[a] = 1.0 / std::sqrt(c[a][l]);
    }
    log_J[l] = log_stretch[0][l] + log_stretch[1][l] + log_stretch[2][l];
    std::array<double, 9> u;
#pragma GCC unroll 24
    for (std::size_t i = 0; i < 3; ++i) {
#pragma GCC unroll 24
      for (std::size_t j = 0; j < 3; ++j) {
        u[3 * i + j] = inverse_stretch[0] * N[3 * i][l] * N[3 * j][l] +
                       inverse_stretch[1] * N[3 * i + 1][l] * N[3 * j + 1][l] +
                       inverse_stretch[2] * N[3 * i + 2][l] * N[3 * j + 2][l];
      }
    }
#pragma GCC unroll 24
    for (std::size_t i = 0; i < 3; ++i) {
#pragma GCC unroll 24
      for (std::size_t j = 0; j < 3; ++j) {
        R[3 * i + j][l] =
            F[3 * i][l] * u[j] + F[3 * i + 1][l] * u[3 + j] + F[3 * i + 2][l] * u[6 + j];
      }
    }
  }
  return outside == 0;
}

/// Compressible Ogden with the Hill volumetric term (OgdenHill::principal): Kirchhoff
/// tau_k = sum mu (l_k^a - J^(-m a)) and the largest longitudinal modulus
/// sum mu ((a - 1) l_k^a + (m a + 1) J^(-m a)), or where that is not positive (a term with
/// mu a < 0 winning, far out) its bound sum |mu| (|a - 1| l_k^a + |m a + 1| J^(-m a))
/// (OgdenHill::wave_modulus_bound). False for an exponent out of range.
bool hill_principal(const OgdenHill& elastic, const LaneKinematics& k, std::array<Lanes, 3>& tau,
                    Lanes& modulus) {
  std::array<Lanes, 3> wave{};
  std::array<Lanes, 3> bound{};
  tau = {};
  int outside = 0;
  const double m = elastic.volumetric_exponent();
  for (const OgdenTerm& t : elastic.parameters().terms) {
    const double ma = m * t.alpha;
    const double mu = t.mu_MPa;
    const double alpha = t.alpha;
    const double mu_magnitude = std::abs(mu);
    const double p_magnitude = std::abs(alpha - 1.0);
    const double q_magnitude = std::abs(ma + 1.0);
#pragma GCC ivdep
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double x = -ma * k.log_J[l];
      outside += x > -700.0 && x < 700.0 ? 0 : 1;
      const double q = tensor::exp_in_range(x);
#pragma GCC unroll 3
      for (std::size_t a = 0; a < 3; ++a) {
        const double y = alpha * k.log_stretch[a][l];
        outside += y > -700.0 && y < 700.0 ? 0 : 1;
        const double p = tensor::exp_in_range(y);
        tau[a][l] += mu * (p - q);
        wave[a][l] += mu * ((alpha - 1.0) * p + (ma + 1.0) * q);
        bound[a][l] += mu_magnitude * (p_magnitude * p + q_magnitude * q);
      }
    }
  }
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const double largest = tensor::max3(wave[0][l], wave[1][l], wave[2][l]);
    modulus[l] = largest > 0.0 ? largest : tensor::max3(bound[0][l], bound[1][l], bound[2][l]);
  }
  return outside == 0;
}

/// Ogden on the isochoric stretches plus K (J - 1 - ln J) (OgdenDecoupled::principal):
/// deviatoric Kirchhoff stress, volumetric Kirchhoff pressure K (J - 1), the longitudinal
/// modulus (or its bound where a term with mu a < 0 wins) and the shear modulus.
bool decoupled_principal(const OgdenHillParameters& ogden, double K, const LaneKinematics& k,
                         std::array<Lanes, 3>& dev, Lanes& volumetric, Lanes& modulus,
                         Lanes& shear) {
  std::array<Lanes, 3> iso;
  std::array<Lanes, 3> tangent_sum;
  std::array<Lanes, 3> bound;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const double third = k.log_J[l] / 3.0;
#pragma GCC unroll 3
    for (std::size_t a = 0; a < 3; ++a) {
      iso[a][l] = k.log_stretch[a][l] - third;
      dev[a][l] = 0.0;
      tangent_sum[a][l] = K;
      bound[a][l] = K;
    }
  }
  int outside = 0;
  for (const OgdenTerm& t : ogden.terms) {
    const double mu = t.mu_MPa;
    const double alpha = t.alpha;
    const double mu_alpha = mu * alpha;
    const double magnitude = std::abs(mu_alpha);
#pragma GCC ivdep
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double y0 = alpha * iso[0][l];
      const double y1 = alpha * iso[1][l];
      const double y2 = alpha * iso[2][l];
      outside += y0 > -700.0 && y0 < 700.0 && y1 > -700.0 && y1 < 700.0 && y2 > -700.0 && y2 < 700.0
                     ? 0
                     : 1;
      const double p0 = tensor::exp_in_range(y0);
      const double p1 = tensor::exp_in_range(y1);
      const double p2 = tensor::exp_in_range(y2);
      const double s = p0 + p1 + p2;
      dev[0][l] += mu * (p0 - s / 3.0);
      dev[1][l] += mu * (p1 - s / 3.0);
      dev[2][l] += mu * (p2 - s / 3.0);
      const double t0 = p0 / 3.0 + s / 9.0;
      const double t1 = p1 / 3.0 + s / 9.0;
      const double t2 = p2 / 3.0 + s / 9.0;
      tangent_sum[0][l] += mu_alpha * t0;
      tangent_sum[1][l] += mu_alpha * t1;
      tangent_sum[2][l] += mu_alpha * t2;
      bound[0][l] += magnitude * t0;
      bound[1][l] += magnitude * t1;
      bound[2][l] += magnitude * t2;
    }
  }
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const double m0 = tangent_sum[0][l] - dev[0][l];
    const double m1 = tangent_sum[1][l] - dev[1][l];
    const double m2 = tangent_sum[2][l] - dev[2][l];
    const double largest = tensor::max3(m0, m1, m2);
    const double largest_bound = tensor::max3(bound[0][l], bound[1][l], bound[2][l]);
    const double largest_dev =
        tensor::max3(std::abs(dev[0][l]), std::abs(dev[1][l]), std::abs(dev[2][l]));
    const double m = largest > 0.0 ? largest : largest_bound + largest_dev;
    modulus[l] = m;
    shear[l] = std::max(m - K, (largest_bound - K) / 3.0);
    outside += k.log_J[l] > -700.0 && k.log_J[l] < 700.0 ? 0 : 1;
    volumetric[l] = K * (tensor::exp_in_range(k.log_J[l]) - 1.0);
  }
  return outside == 0;
}

/// Principal Cauchy stresses tau_k / J from the Kirchhoff ones.
std::array<Lanes, 3> cauchy_principal(const std::array<Lanes, 3>& kirchhoff, const Lanes& J) {
  std::array<Lanes, 3> cauchy;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    cauchy[0][l] = kirchhoff[0][l] / J[l];
    cauchy[1][l] = kirchhoff[1][l] / J[l];
    cauchy[2][l] = kirchhoff[2][l] / J[l];
  }
  return cauchy;
}

/// The Prony recurrence (PronySeries::advance) on the unrotated stress sum_k s_k N_k N_k^T
/// with principal values `principal` (Cauchy): writes that stress and the hereditary terms
/// into the new states and returns G_inf s + sum h_i (s itself with `viscoelastic` off). The
/// states are point-major: read and written in plain loops, the arithmetic in packed ones.
/// `extra`: the unrotated Cauchy stress of a further elastic term added to the principal one
/// before the recurrence (the skin's through-thickness term; nullptr: none).
void prony_recurrence(const PronySeries& prony, std::span<const PronyFactors> factors,
                      bool viscoelastic, const std::array<Lanes, 3>& principal, const LaneMatrix& N,
                      const double* state_old, double* state_new, std::array<Lanes, 6>& total,
                      const std::array<Lanes, 6>* extra = nullptr) {
  const auto old = [state_old](std::size_t v, std::size_t l) {
    return state_old[lane_state_index(v, l)];
  };
  std::array<Lanes, 6> s;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const double p0 = principal[0][l];
    const double p1 = principal[1][l];
    const double p2 = principal[2][l];
    const auto n = [&N, l](std::size_t k) { return N[k][l]; }; // n(3 i + k): N_k(i)
    s[0][l] = p0 * n(0) * n(0) + p1 * n(1) * n(1) + p2 * n(2) * n(2);
    s[1][l] = p0 * n(3) * n(3) + p1 * n(4) * n(4) + p2 * n(5) * n(5);
    s[2][l] = p0 * n(6) * n(6) + p1 * n(7) * n(7) + p2 * n(8) * n(8);
    s[3][l] = p0 * n(3) * n(6) + p1 * n(4) * n(7) + p2 * n(5) * n(8);
    s[4][l] = p0 * n(0) * n(6) + p1 * n(1) * n(7) + p2 * n(2) * n(8);
    s[5][l] = p0 * n(0) * n(3) + p1 * n(1) * n(4) + p2 * n(2) * n(5);
  }
  if (extra != nullptr) {
#pragma GCC ivdep
    for (std::size_t l = 0; l < kLanes; ++l) {
#pragma GCC unroll 6
      for (std::size_t v = 0; v < 6; ++v) {
        s[v][l] += (*extra)[v][l];
      }
    }
  }
  const double g_inf = prony.g_infinity();
  std::array<Lanes, 6> increment;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
#pragma GCC unroll 6
    for (std::size_t v = 0; v < 6; ++v) {
      increment[v][l] = s[v][l] - old(v, l);
      total[v][l] = viscoelastic ? g_inf * s[v][l] : s[v][l];
    }
  }
  for (std::size_t i = 0; i < static_cast<std::size_t>(prony.size()); ++i) {
    if (!viscoelastic || prony.parameters().terms[i].g == 0.0) {
      continue; // h_i keeps its initial value in both state buffers: no memory traffic
    }
    const PronyFactors f = factors[i];
    for (std::size_t v = 0; v < 6; ++v) {
      const double* h_old = state_old + lane_state_index(6 + 6 * i + v, 0);
      double* h_new = state_new + lane_state_index(6 + 6 * i + v, 0);
#pragma GCC ivdep
      for (std::size_t l = 0; l < kLanes; ++l) {
        const double h = f.decay * h_old[l] + f.weight * increment[v][l];
        total[v][l] += h;
        h_new[l] = h;
      }
    }
  }
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
#pragma GCC unroll 6
    for (std::size_t v = 0; v < 6; ++v) {
      state_new[lane_state_index(v, l)] = s[v][l];
    }
  }
}

/// Cauchy stress R (kept s) R^T from the unrotated Voigt stress s (rotate_to_current).
void rotate_to_current(const LaneMatrix& R, const Lanes& kept, const std::array<Lanes, 6>& s,
                       tensor::LaneSymmetric& cauchy) {
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    std::array<double, 9> rs; // R (kept s)
#pragma GCC unroll 3
    for (std::size_t i = 0; i < 3; ++i) {
#pragma GCC unroll 3
      for (std::size_t j = 0; j < 3; ++j) {
        rs[3 * i + j] = R[3 * i][l] * (kept[l] * s[kVoigtIndex[0][j]][l]) +
                        R[3 * i + 1][l] * (kept[l] * s[kVoigtIndex[1][j]][l]) +
                        R[3 * i + 2][l] * (kept[l] * s[kVoigtIndex[2][j]][l]);
      }
    }
#pragma GCC unroll 3
    for (std::size_t i = 0; i < 3; ++i) {
#pragma GCC unroll 3
      for (std::size_t j = i; j < 3; ++j) {
        cauchy[kVoigtIndex[i][j]][l] = rs[3 * i] * R[3 * j][l] + rs[3 * i + 1] * R[3 * j + 1][l] +
                                       rs[3 * i + 2] * R[3 * j + 2][l];
      }
    }
  }
}

/// The largest principal stretch so far: max(state, lambda_max), written to the new state.
void track_max_stretch(const LaneKinematics& k, const double* state_old, double* state_new,
                       std::size_t at, Lanes& max_stretch) {
  const double* old = state_old + lane_state_index(at, 0);
  double* kept = state_new + lane_state_index(at, 0);
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    max_stretch[l] = std::max(old[l], std::sqrt(tensor::max3(k.c[0][l], k.c[1][l], k.c[2][l])));
    kept[l] = max_stretch[l];
  }
}

/// ThroughThickness::stress per lane: U n = sum_k lam_k (N_k . n) N_k with the lane's reference
/// normal n from the state (copied to state_new), the term's unrotated Cauchy stress in `s` and
/// its stiffness along n in `stiffness` (both 0 where lam_N >= 1); lam_N^a as exp_in_range(a/2
/// ln lam_N^2), so the point law's std::pow and this agree to rounding. False (the caller runs
/// the point law) if a lane's exponent leaves exp_in_range's range.
bool through_thickness_lanes(const ThroughThickness& term, std::size_t normal_at,
                             const LaneKinematics& k, const double* state_old, double* state_new,
                             std::array<Lanes, 6>& s, Lanes& stiffness) {
  const double mu = term.parameters().mu_MPa;
  const double half_alpha = 0.5 * term.parameters().alpha;
  std::array<Lanes, 3> n;
  for (std::size_t i = 0; i < 3; ++i) {
#pragma GCC ivdep
    for (std::size_t l = 0; l < kLanes; ++l) {
      n[i][l] = state_old[lane_state_index(normal_at + i, l)];
      state_new[lane_state_index(normal_at + i, l)] = n[i][l];
    }
  }
  int outside = 0;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    double u0 = 0.0;
    double u1 = 0.0;
    double u2 = 0.0;
#pragma GCC unroll 3
    for (std::size_t q = 0; q < 3; ++q) { // principal direction q: N[3 i + q] its component i
      const double along = k.N[q][l] * n[0][l] + k.N[3 + q][l] * n[1][l] + k.N[6 + q][l] * n[2][l];
      const double scaled = std::sqrt(k.c[q][l]) * along;
      u0 += scaled * k.N[q][l];
      u1 += scaled * k.N[3 + q][l];
      u2 += scaled * k.N[6 + q][l];
    }
    const double lam2 = u0 * u0 + u1 * u1 + u2 * u2;
    const double x = half_alpha * tensor::log_in_range(std::max(lam2, 1.0e-300));
    outside += x > -700.0 && x < 700.0 ? 0 : 1;
    const double power = tensor::exp_in_range(std::clamp(x, -700.0, 700.0));
    const bool active = lam2 < 1.0;
    const double c = active ? mu * (power - 1.0) / (lam2 * k.J[l]) : 0.0;
    s[0][l] = c * u0 * u0;
    s[1][l] = c * u1 * u1;
    s[2][l] = c * u2 * u2;
    s[3][l] = c * u1 * u2;
    s[4][l] = c * u0 * u2;
    s[5][l] = c * u0 * u1;
    stiffness[l] = active ? mu * 2.0 * half_alpha * power / k.J[l] : 0.0;
  }
  return outside == 0;
}

/// QlvOgdenDamage::update: Ogden-Hill (plus the through-thickness term), Prony on the elastic
/// stress, (1 - D(lambda_max)).
bool skin_lanes(const QlvOgdenDamage& law, std::span<const PronyFactors> factors,
                const LaneKinematics& k, const double* state_old, double* state_new,
                LaneResponse& out) {
  std::array<Lanes, 3> tau;
  Lanes modulus;
  if (!hill_principal(law.core().elastic(), k, tau, modulus)) {
    return false;
  }
  const std::array<Lanes, 3> principal = cauchy_principal(tau, k.J);
  const QlvOgdenDamageParameters& p = law.parameters();
  std::array<Lanes, 6> normal_term;
  Lanes normal_stiffness{};
  const ThroughThickness* term = law.through_thickness();
  if (term != nullptr && !through_thickness_lanes(*term, law.normal_offset(), k, state_old,
                                                  state_new, normal_term, normal_stiffness)) {
    return false;
  }
  std::array<Lanes, 6> total;
  prony_recurrence(law.core().prony(), factors, p.switches.viscoelastic, principal, k.N, state_old,
                   state_new, total, term != nullptr ? &normal_term : nullptr);
  track_max_stretch(k, state_old, state_new, law.max_stretch_offset(), out.max_stretch);
  const StretchDamage damage_law = law.damage_law(); // a copy: four doubles, no aliasing
  const bool damage = p.switches.damage;
  const double density = p.density_g_per_mm3;
  Lanes kept;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const double d = damage ? damage_law.damage(out.max_stretch[l]) : 0.0; // the scalar law's
    out.damage[l] = d;
    kept[l] = 1.0 - d;
    out.wave_speed_mm_per_ms[l] =
        std::sqrt((modulus[l] + std::max(0.0, normal_stiffness[l])) / density);
    out.hourglass_wave_speed_mm_per_ms[l] = 0.0;
  }
  rotate_to_current(k.R, kept, total, out.cauchy_MPa);
  for (std::size_t l = 0; l < kLanes; ++l) {
    out.failed[l] = damage_law.failed(out.max_stretch[l]);
  }
  return true;
}

/// OgdenProny::update: Ogden-Hill with Prony on the whole stress, or the decoupled form with
/// Prony on the deviator and the volumetric pressure added; no damage.
bool ogden_prony_lanes(const OgdenProny& law, std::span<const PronyFactors> factors,
                       const LaneKinematics& k, const double* state_old, double* state_new,
                       LaneResponse& out) {
  const OgdenPronyParameters& p = law.parameters();
  const double density = p.density_g_per_mm3;
  const bool decoupled = p.volumetric == Volumetric::decoupled;
  std::array<Lanes, 3> principal_kirchhoff;
  Lanes volumetric{};
  Lanes modulus;
  Lanes shear{};
  if (decoupled ? !decoupled_principal(p.ogden, law.core().elastic().bulk_modulus_MPa(), k,
                                       principal_kirchhoff, volumetric, modulus, shear)
                : !hill_principal(law.core().elastic(), k, principal_kirchhoff, modulus)) {
    return false;
  }
  const std::array<Lanes, 3> principal = cauchy_principal(principal_kirchhoff, k.J);
  std::array<Lanes, 6> total;
  prony_recurrence(law.core().prony(), factors, true, principal, k.N, state_old, state_new, total);
  track_max_stretch(k, state_old, state_new, law.max_stretch_offset(), out.max_stretch);
  Lanes kept;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const double pressure = volumetric[l] / k.J[l]; // 0 in the Hill form
    total[0][l] += pressure;
    total[1][l] += pressure;
    total[2][l] += pressure;
    kept[l] = 1.0;
    out.wave_speed_mm_per_ms[l] = std::sqrt(modulus[l] / density);
    out.hourglass_wave_speed_mm_per_ms[l] = decoupled ? std::sqrt(shear[l] / density) : 0.0;
    out.damage[l] = 0.0;
  }
  rotate_to_current(k.R, kept, total, out.cauchy_MPa);
  out.failed.fill(false);
  return true;
}

} // namespace

bool has_lanes(const Material& m) {
  return std::holds_alternative<QlvOgdenDamage>(m) || std::holds_alternative<OgdenProny>(m);
}

void lane_kinematics(std::span<const LaneMatrix> F, std::span<LaneKinematics> k,
                     std::span<bool> valid) {
  std::array<tensor::LaneSymmetric, tensor::kLaneGroups> C;
  std::array<bool, tensor::kLaneGroups> finite{};
  std::array<bool, tensor::kLaneGroups> converged{};
  for (std::size_t first = 0; first < F.size(); first += tensor::kLaneGroups) {
    const std::size_t n = std::min(tensor::kLaneGroups, F.size() - first);
    std::array<std::array<Lanes, 3>, tensor::kLaneGroups> values;
    std::array<LaneMatrix, tensor::kLaneGroups> vectors;
    for (std::size_t b = 0; b < n; ++b) {
      finite[b] = stretch_tensor(F[first + b], k[first + b].J, C[b]);
    }
    tensor::eigen_symmetric_groups(std::span(C.data(), n), std::span(values.data(), n),
                                   std::span(vectors.data(), n), std::span(converged.data(), n));
    for (std::size_t b = 0; b < n; ++b) {
      LaneKinematics& kb = k[first + b];
      kb.c = values[b];
      kb.N = vectors[b];
      valid[first + b] = finite[b] && converged[b] && finish_kinematics(F[first + b], kb);
    }
  }
}

bool update_lanes(const Material& m, std::span<const PronyFactors> factors, const LaneKinematics& k,
                  const double* state_old, double* state_new, LaneResponse& out) {
  if (const auto* skin = std::get_if<QlvOgdenDamage>(&m)) {
    return skin_lanes(*skin, factors, k, state_old, state_new, out);
  }
  if (const auto* tissue = std::get_if<OgdenProny>(&m)) {
    return ogden_prony_lanes(*tissue, factors, k, state_old, state_new, out);
  }
  return false;
}

bool update_lanes(const Material& m, std::span<const PronyFactors> factors, const LaneMatrix& F,
                  const double* state_old, double* state_new, LaneResponse& out) {
  if (!has_lanes(m)) {
    return false;
  }
  LaneKinematics k;
  std::array<bool, 1> valid{};
  lane_kinematics(std::span(&F, 1), std::span(&k, 1), valid);
  return valid[0] && update_lanes(m, factors, k, state_old, state_new, out);
}

void lane_state_get(const double* group, std::size_t lane, std::span<double> state) {
  for (std::size_t v = 0; v < state.size(); ++v) {
    state[v] = group[lane_state_index(v, lane)];
  }
}

void lane_state_set(double* group, std::size_t lane, std::span<const double> state) {
  for (std::size_t v = 0; v < state.size(); ++v) {
    group[lane_state_index(v, lane)] = state[v];
  }
}

} // namespace dermadyn::material
