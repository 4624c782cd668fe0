#include "material/qlv_ogden_damage_lanes.hpp"

#include <algorithm>
#include <cmath>

namespace dermadyn::material {

using tensor::kLanes;
using tensor::Lanes;

bool update_lanes(const QlvOgdenDamage& law, std::span<const PronyFactors> factors,
                  const tensor::LaneMatrix& F, const double* state_old, double* state_new,
                  std::size_t stride, LaneResponse& out) {
  const QlvOgdenDamageParameters& p = law.parameters();
  const OgdenHill& elastic = law.core().elastic();
  const PronySeries& prony = law.core().prony();

  // Kinematics: det F, C = F^T F, and its eigen-decomposition (principal_kinematics).
  Lanes J;
  tensor::LaneSymmetric C;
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
  if (outside > 0) {
    return false;
  }
  std::array<Lanes, 3> c;
  tensor::LaneMatrix N; // N[3 i + k]: component i of principal direction k
  if (!tensor::eigen_symmetric_lanes(C, c, N)) {
    return false;
  }
  std::array<Lanes, 3> log_stretch;
  Lanes log_J;
  tensor::LaneMatrix R; // R = F U^-1, U^-1 = sum_k N_k N_k^T / lambda_k
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    std::array<double, 3> inverse_stretch;
#pragma GCC unroll 24
    for (std::size_t k = 0; k < 3; ++k) {
      outside += c[k][l] > 1.0e-300 ? 0 : 1;
      log_stretch[k][l] = 0.5 * tensor::log_in_range(std::max(c[k][l], 1.0e-300));
      inverse_stretch[k] = 1.0 / std::sqrt(c[k][l]);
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

  // Compressible Ogden (OgdenHill::principal): tau_k = sum mu (l_k^a - J^(-m a)) and the
  // longitudinal modulus sum mu ((a - 1) l_k^a + (m a + 1) J^(-m a)).
  std::array<Lanes, 3> tau{};
  std::array<Lanes, 3> wave{};
  const double m = elastic.volumetric_exponent();
  for (const OgdenTerm& t : elastic.parameters().terms) {
    const double ma = m * t.alpha;
#pragma GCC ivdep
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double x = -ma * log_J[l];
      outside += x > -700.0 && x < 700.0 ? 0 : 1;
      const double q = tensor::exp_in_range(x);
#pragma GCC unroll 24
      for (std::size_t k = 0; k < 3; ++k) {
        const double y = t.alpha * log_stretch[k][l];
        outside += y > -700.0 && y < 700.0 ? 0 : 1;
        const double pk = tensor::exp_in_range(y);
        tau[k][l] += t.mu_MPa * (pk - q);
        wave[k][l] += t.mu_MPa * ((t.alpha - 1.0) * pk + (ma + 1.0) * q);
      }
    }
  }
  if (outside > 0) {
    return false;
  }

  // Elastic Cauchy stress in the unrotated frame, the Prony recurrence on it
  // (PronySeries::advance), damage on the largest stretch so far, and the rotation back.
  const std::size_t terms = static_cast<std::size_t>(prony.size());
  const double g_inf = prony.g_infinity();
  const bool viscoelastic = p.switches.viscoelastic;
  const StretchDamage& damage = law.damage_law();
  const StretchDamageParameters& dp = damage.parameters();
  const std::size_t max_at = law.max_stretch_offset();
  const double density = p.density_g_per_mm3;
  // The states are point-major: read and written in plain loops, the arithmetic in packed
  // ones.
  std::array<Lanes, 6> sigma_e_old;
  Lanes max_stretch_old;
  for (std::size_t l = 0; l < kLanes; ++l) {
    for (std::size_t v = 0; v < 6; ++v) {
      sigma_e_old[v][l] = state_old[l * stride + v];
    }
    max_stretch_old[l] = state_old[l * stride + max_at];
  }
  std::array<Lanes, 6> sigma_e;
  std::array<Lanes, 6> increment;
  std::array<Lanes, 6> total;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const double p0 = tau[0][l] / J[l];
    const double p1 = tau[1][l] / J[l];
    const double p2 = tau[2][l] / J[l];
    const auto n = [&N, l](std::size_t k) { return N[k][l]; }; // n(3 i + k): N_k(i)
    // sum_k p_k N_k N_k^T, Voigt order.
    sigma_e[0][l] = p0 * n(0) * n(0) + p1 * n(1) * n(1) + p2 * n(2) * n(2);
    sigma_e[1][l] = p0 * n(3) * n(3) + p1 * n(4) * n(4) + p2 * n(5) * n(5);
    sigma_e[2][l] = p0 * n(6) * n(6) + p1 * n(7) * n(7) + p2 * n(8) * n(8);
    sigma_e[3][l] = p0 * n(3) * n(6) + p1 * n(4) * n(7) + p2 * n(5) * n(8);
    sigma_e[4][l] = p0 * n(0) * n(6) + p1 * n(1) * n(7) + p2 * n(2) * n(8);
    sigma_e[5][l] = p0 * n(0) * n(3) + p1 * n(1) * n(4) + p2 * n(2) * n(5);
  }
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
#pragma GCC unroll 6
    for (std::size_t v = 0; v < 6; ++v) {
      increment[v][l] = sigma_e[v][l] - sigma_e_old[v][l];
      total[v][l] = viscoelastic ? g_inf * sigma_e[v][l] : sigma_e[v][l];
    }
  }
  for (std::size_t i = 0; i < terms; ++i) {
    const PronyFactors f = factors[i];
    if (!viscoelastic || prony.parameters().terms[i].g == 0.0) {
      continue; // h_i keeps its initial value in both state buffers: no memory traffic
    }
    for (std::size_t v = 0; v < 6; ++v) {
      const std::size_t at = 6 + 6 * i + v;
      Lanes h;
      for (std::size_t l = 0; l < kLanes; ++l) {
        h[l] = state_old[l * stride + at];
      }
#pragma GCC ivdep
      for (std::size_t l = 0; l < kLanes; ++l) {
        h[l] = f.decay * h[l] + f.weight * increment[v][l];
        total[v][l] += h[l];
      }
      for (std::size_t l = 0; l < kLanes; ++l) {
        state_new[l * stride + at] = h[l];
      }
    }
  }
  Lanes max_stretch_new;
  int unstable = 0;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const double stretch = std::sqrt(tensor::max3(c[0][l], c[1][l], c[2][l]));
    const double max_stretch = std::max(max_stretch_old[l], stretch);
    max_stretch_new[l] = max_stretch;
    const double x = max_stretch - dp.initiation_stretch;
    const double d =
        p.switches.damage && x > 0.0 ? std::clamp(dp.d1 * x + dp.d2 * x * x, 0.0, 1.0) : 0.0;
    const double kept = 1.0 - d;
    // sigma = R ((1 - D) s) R^T.
    std::array<double, 9> rs; // R s
#pragma GCC unroll 24
    for (std::size_t i = 0; i < 3; ++i) {
#pragma GCC unroll 24
      for (std::size_t j = 0; j < 3; ++j) {
        rs[3 * i + j] = R[3 * i][l] * (kept * total[kVoigtIndex[0][j]][l]) +
                        R[3 * i + 1][l] * (kept * total[kVoigtIndex[1][j]][l]) +
                        R[3 * i + 2][l] * (kept * total[kVoigtIndex[2][j]][l]);
      }
    }
#pragma GCC unroll 24
    for (std::size_t i = 0; i < 3; ++i) {
#pragma GCC unroll 24
      for (std::size_t j = i; j < 3; ++j) {
        out.cauchy_MPa[kVoigtIndex[i][j]][l] = rs[3 * i] * R[3 * j][l] +
                                               rs[3 * i + 1] * R[3 * j + 1][l] +
                                               rs[3 * i + 2] * R[3 * j + 2][l];
      }
    }
    const double modulus = tensor::max3(wave[0][l], wave[1][l], wave[2][l]);
    unstable += modulus > 0.0 ? 0 : 1;
    out.wave_speed_mm_per_ms[l] = std::sqrt(std::max(modulus, 0.0) / density);
    out.damage[l] = d;
    out.max_stretch[l] = max_stretch;
  }
  for (std::size_t l = 0; l < kLanes; ++l) {
    out.failed[l] = max_stretch_new[l] >= dp.failure_stretch;
    for (std::size_t v = 0; v < 6; ++v) {
      state_new[l * stride + v] = sigma_e[v][l];
    }
    state_new[l * stride + max_at] = max_stretch_new[l];
  }
  return unstable == 0;
}

} // namespace dermadyn::material
