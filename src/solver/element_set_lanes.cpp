// The packed kernels of the solver: tensor::kLanes consecutive one-point elements of one block
// at once (ElementSet::packed_forces), and the eight points of a selective element at once
// with its kinematics (packed_selective), for the laws of material/law_lanes.hpp. The same
// equations as element_force, one_point_stress and selective_stress in lane loops; those stay the
// reference and the fallback.

#include "material/law_lanes.hpp"
#include "solver/element_physics.hpp"
#include "solver/element_set.hpp"
#include "tensor/cache_aligned.hpp"
#include "tensor/fast_math.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dermadyn::solver {

using tensor::kLanes;
using tensor::Lanes;
using tensor::Mat3;
using tensor::Vec3;

namespace {

/// Four times the squared area of face (a, b, c, d) of lane l (face_area_squared_times_4).
[[gnu::always_inline]] inline double face_area_squared_times_4(const LaneNodes& x, std::size_t l,
                                                               std::size_t a, std::size_t b,
                                                               std::size_t c, std::size_t d) {
  const double p0 = x[c][0][l] - x[a][0][l];
  const double p1 = x[c][1][l] - x[a][1][l];
  const double p2 = x[c][2][l] - x[a][2][l];
  const double q0 = x[d][0][l] - x[b][0][l];
  const double q1 = x[d][1][l] - x[b][1][l];
  const double q2 = x[d][2][l] - x[b][2][l];
  const double n0 = p1 * q2 - p2 * q1;
  const double n1 = p2 * q0 - p0 * q2;
  const double n2 = p0 * q1 - p1 * q0;
  return n0 * n0 + n1 * n1 + n2 * n2;
}

/// The identity in every lane: the F of a batch prepare_packed does not run.
constexpr tensor::LaneMatrix kIdentityLanes = [] {
  tensor::LaneMatrix m{};
  for (const std::size_t k : {0, 4, 8}) {
    m[k].fill(1.0);
  }
  return m;
}();

/// Asks for the cache lines of [begin, begin + bytes), to read or to write.
void prefetch_lines(const void* begin, std::size_t bytes, bool write) {
  const auto* p = static_cast<const char*>(begin);
  for (std::size_t at = 0; at < bytes; at += tensor::kCacheLineBytes) {
    if (write) {
      __builtin_prefetch(p + at, 1);
    } else {
      __builtin_prefetch(p + at);
    }
  }
}

/// The symmetric tensor of lane l from its Voigt lanes (xx, yy, zz, yz, xz, xy).
Mat3 lane_tensor(const tensor::LaneSymmetric& voigt, std::size_t l) {
  const auto v = [&](std::size_t k) { return voigt[k][l]; };
  Mat3 m;
  m << v(0), v(5), v(4), v(5), v(1), v(3), v(4), v(3), v(2);
  return m;
}

/// Stage 2 of packed_forces: the reference and current gradients and volumes, and
/// F = sum_a x_a b0_a^T / V0; false if a lane is inverted.
[[gnu::always_inline]] inline bool batch_kinematics(const BatchNodes& n, BatchKinematics& k) {
  hex8_gradient_lanes(n.X, k.b0, k.volume0);
  hex8_gradient_lanes(n.x, k.b, k.volume);
  int inverted = 0;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    inverted += k.volume[l] > 0.0 ? 0 : 1;
#pragma GCC unroll 24
    for (std::size_t i = 0; i < 3; ++i) {
#pragma GCC unroll 24
      for (std::size_t j = 0; j < 3; ++j) {
        double f = 0.0;
#pragma GCC unroll 24
        for (std::size_t a = 0; a < 8; ++a) {
          f += n.x[a][i][l] * k.b0[a][j][l];
        }
        k.F[3 * i + j][l] = f / k.volume0[l];
      }
    }
  }
  return inverted == 0;
}

/// Stage 4: the stress forces sigma b_a, the stress power, div v and sum |b_a|^2, lane by
/// lane; false if a lane's stress is not finite. Intermediate values live in lane arrays
/// between short loops: what the vectoriser handles.
[[gnu::always_inline]] inline bool stress_forces(const material::LaneResponse& r,
                                                 const BatchNodes& n, const BatchKinematics& k,
                                                 BatchForces& f) {
  int non_finite = 0;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const auto sigma = [&r, l](std::size_t voigt) { return r.cauchy_MPa[voigt][l]; };
    const double sxx = sigma(0);
    const double syy = sigma(1);
    const double szz = sigma(2);
    const double syz = sigma(3);
    const double sxz = sigma(4);
    const double sxy = sigma(5);
    non_finite += std::isfinite(sxx + syy + szz + syz + sxz + sxy) ? 0 : 1;
    double div = 0.0;
    double squares = 0.0;
    double power = 0.0;
#pragma GCC unroll 8
    for (std::size_t a = 0; a < 8; ++a) {
      const double b0 = k.b[a][0][l];
      const double b1 = k.b[a][1][l];
      const double b2 = k.b[a][2][l];
      const double f0 = sxx * b0 + sxy * b1 + sxz * b2;
      const double f1 = sxy * b0 + syy * b1 + syz * b2;
      const double f2 = sxz * b0 + syz * b1 + szz * b2;
      f.force[a][0][l] = f0;
      f.force[a][1][l] = f1;
      f.force[a][2][l] = f2;
      div += n.v[a][0][l] * b0 + n.v[a][1][l] * b1 + n.v[a][2][l] * b2;
      squares += b0 * b0 + b1 * b1 + b2 * b2;
      power += n.v[a][0][l] * f0 + n.v[a][1][l] * f1 + n.v[a][2][l] * f2;
    }
    f.stress_power[l] = power;
    f.divergence[l] = div / k.volume[l];
    f.bb[l] = squares;
  }
  return non_finite == 0;
}

/// Stage 5: the linear + quadratic bulk viscosity on compression (its forces -q b_a added),
/// the hourglass coefficient and the stable step (element_physics.hpp).
[[gnu::always_inline]] inline void bulk_and_step(const Controls& c, bool viscous,
                                                 double material_dt_ms, const BatchNodes& n,
                                                 const BatchKinematics& k,
                                                 const material::LaneResponse& r,
                                                 const Lanes& density, BatchForces& f) {
  // Controls as locals: a load under a condition would need a masked load.
  const double linear = c.bulk_viscosity_linear;
  const double quadratic = c.bulk_viscosity_quadratic;
  const double hourglass_coefficient_c = c.hourglass_coefficient;
  Lanes largest_area;      // the largest face area squared times 4
  Lanes volume_two_thirds; // V^(2/3) as exp(2/3 ln V), for the viscous hourglass coefficient
  Lanes bulk_q;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    volume_two_thirds[l] = tensor::exp_in_range(2.0 / 3.0 * tensor::log_in_range(k.volume[l]));
    const auto area = [&](std::size_t face) {
      const auto& q = kHexFaces[face];
      return face_area_squared_times_4(n.x, l, q[0], q[1], q[2], q[3]);
    };
    largest_area[l] =
        std::max(tensor::max3(area(0), area(1), area(2)), tensor::max3(area(3), area(4), area(5)));
  }
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const double V = k.volume[l];
    const double div = f.divergence[l];
    const double wave = r.wave_speed_mm_per_ms[l];
    const bool compressing = compressing_beyond_rest(div, wave, V, f.bb[l]);
    const double length = compressing ? V / (0.5 * std::sqrt(largest_area[l])) : 0.0;
    const double rho = density[l] * k.volume0[l] / V;
    const BulkViscosity bulk =
        bulk_viscosity(compressing, rho, length, div, wave, linear, quadratic);
    bulk_q[l] = bulk.q;
    f.bulk_power[l] = bulk.q * -div * V;
    f.coefficient[l] = hourglass_coefficient(viscous, hourglass_coefficient_c, rho,
                                             r.hourglass_wave_speed_mm_per_ms[l], wave,
                                             volume_two_thirds[l], f.bb[l], V, material_dt_ms);
    f.step[l] = stable_step(V, f.bb[l], bulk.speed, wave);
  }
  for (std::size_t a = 0; a < 8; ++a) {
    for (std::size_t i = 0; i < 3; ++i) {
#pragma GCC ivdep
      for (std::size_t l = 0; l < kLanes; ++l) {
        f.force[a][i][l] -= bulk_q[l] * k.b[a][i][l];
      }
    }
  }
}

/// Stage 6: FB hourglass control, mode by mode: gamma_m = Gamma_m - (Gamma_m . x) . b / V,
/// modal velocities q_m = v . gamma_m, resisting forces Q_m (viscous: c q_m; stiffness: the
/// sum of c q_m over the steps, `hourglass` carrying it).
[[gnu::always_inline]] inline void hourglass_forces(bool viscous, const BatchNodes& n,
                                                    const BatchKinematics& k,
                                                    std::array<Lanes, 12>& hourglass,
                                                    BatchForces& f) {
  f.hourglass_power = Lanes{};
  for (std::size_t m = 0; m < 4; ++m) {
    const Nodal8& G = kGamma[m];
#pragma GCC ivdep
    for (std::size_t l = 0; l < kLanes; ++l) {
      double gx0 = 0.0;
      double gx1 = 0.0;
      double gx2 = 0.0;
#pragma GCC unroll 8
      for (std::size_t a = 0; a < 8; ++a) {
        gx0 += G[a] * n.x[a][0][l];
        gx1 += G[a] * n.x[a][1][l];
        gx2 += G[a] * n.x[a][2][l];
      }
      const double inverse_volume = 1.0 / k.volume[l];
      double q0 = 0.0;
      double q1 = 0.0;
      double q2 = 0.0;
#pragma GCC unroll 8
      for (std::size_t a = 0; a < 8; ++a) {
        const double gamma =
            G[a] - (gx0 * k.b[a][0][l] + gx1 * k.b[a][1][l] + gx2 * k.b[a][2][l]) * inverse_volume;
        q0 += gamma * n.v[a][0][l];
        q1 += gamma * n.v[a][1][l];
        q2 += gamma * n.v[a][2][l];
      }
      const double c = f.coefficient[l];
      const double h0 = hourglass[3 * m][l] + c * q0;
      const double h1 = hourglass[3 * m + 1][l] + c * q1;
      const double h2 = hourglass[3 * m + 2][l] + c * q2;
      hourglass[3 * m][l] = h0;
      hourglass[3 * m + 1][l] = h1;
      hourglass[3 * m + 2][l] = h2;
      const double r0 = viscous ? c * q0 : h0;
      const double r1 = viscous ? c * q1 : h1;
      const double r2 = viscous ? c * q2 : h2;
      f.hourglass_power[l] += q0 * r0 + q1 * r1 + q2 * r2;
#pragma GCC unroll 8
      for (std::size_t a = 0; a < 8; ++a) {
        const double gamma =
            G[a] - (gx0 * k.b[a][0][l] + gx1 * k.b[a][1][l] + gx2 * k.b[a][2][l]) * inverse_volume;
        f.force[a][0][l] += gamma * r0;
        f.force[a][1][l] += gamma * r1;
        f.force[a][2][l] += gamma * r2;
      }
    }
  }
}

/// packed_selective's stage 1: F at each point, summed over the nodes in order
/// (point_deformation_gradients); dN[a][j][p] the points' shape-function gradients.
[[gnu::always_inline]] inline tensor::LaneMatrix point_gradients(const Nodes8& x,
                                                                 const LaneNodes& dN) {
  // Entry by entry, a whole lane row accumulated over the nodes in order: the same sums as
  // node by node (0 + x_0 dN_0 + x_1 dN_1 + ...), but GCC keeps each row in one register
  // instead of the 24 scalars it made of the node-by-node loop.
  tensor::LaneMatrix F;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      Lanes sum{};
      for (std::size_t a = 0; a < 8; ++a) {
        const double xi = x[a](static_cast<int>(i));
#pragma GCC ivdep
        for (std::size_t p = 0; p < kLanes; ++p) {
          sum[p] += xi * dN[a][j][p];
        }
      }
      F[3 * i + j] = sum;
    }
  }
  return F;
}

/// Stage 2: F-bar (selective_stress), (J_bar / det F_p)^(1/3) F_p, and F_p^-T = cofactor /
/// det for the forces; false if a point is inverted. The cube root as selective_stress's
/// tensor::fast_cbrt: the near-one iteration in lanes, std::cbrt for a point outside
/// [1/2, 2].
[[gnu::always_inline]] inline bool f_bar(const tensor::LaneMatrix& F, double j_bar,
                                         tensor::LaneMatrix& F_bar,
                                         tensor::LaneMatrix& inverse_transpose) {
  Lanes dilatation; // J_bar / det F_p, then its cube root
  int inverted = 0;
#pragma GCC ivdep
  for (std::size_t p = 0; p < kLanes; ++p) {
    const auto f = [&F, p](std::size_t k) { return F[k][p]; };
    const double c00 = f(4) * f(8) - f(5) * f(7);
    const double c01 = f(5) * f(6) - f(3) * f(8);
    const double c02 = f(3) * f(7) - f(4) * f(6);
    const double det = f(0) * c00 + f(1) * c01 + f(2) * c02;
    inverted += det > 0.0 ? 0 : 1;
    const double safe_det = det > 0.0 ? det : 1.0;
    const double inv = 1.0 / safe_det;
    inverse_transpose[0][p] = c00 * inv;
    inverse_transpose[1][p] = c01 * inv;
    inverse_transpose[2][p] = c02 * inv;
    inverse_transpose[3][p] = (f(2) * f(7) - f(1) * f(8)) * inv;
    inverse_transpose[4][p] = (f(0) * f(8) - f(2) * f(6)) * inv;
    inverse_transpose[5][p] = (f(1) * f(6) - f(0) * f(7)) * inv;
    inverse_transpose[6][p] = (f(1) * f(5) - f(2) * f(4)) * inv;
    inverse_transpose[7][p] = (f(2) * f(3) - f(0) * f(5)) * inv;
    inverse_transpose[8][p] = (f(0) * f(4) - f(1) * f(3)) * inv;
    dilatation[p] = j_bar / safe_det;
  }
  if (inverted != 0) {
    return false; // selective_stress names the point
  }
  Lanes root;
#pragma GCC ivdep
  for (std::size_t p = 0; p < kLanes; ++p) {
    root[p] = tensor::cube_root_near_one(dilatation[p]);
  }
  for (std::size_t p = 0; p < kLanes; ++p) {
    dilatation[p] =
        tensor::near_one_for_cube_root(dilatation[p]) ? root[p] : std::cbrt(dilatation[p]);
  }
#pragma GCC ivdep
  for (std::size_t p = 0; p < kLanes; ++p) {
#pragma GCC unroll 9
    for (std::size_t k = 0; k < 9; ++k) {
      F_bar[k][p] = dilatation[p] * F[k][p];
    }
  }
  return true;
}

/// Stage 4: the nodal forces of the points' deviatoric stresses dev(sigma_p) F_p^-T J_bar dV0_p
/// (selective_forces) and of their volume-mean pressure on the element's b_a.
[[gnu::always_inline]] inline void
selective_forces_lanes(const material::LaneResponse& r, const tensor::LaneMatrix& inverse_transpose,
                       double j_bar, const Lanes& volume0, const LaneNodes& dN,
                       const Hex8Gradient& g, std::array<Vec3, 8>& force) {
  tensor::LaneMatrix W;
  Lanes pressure_volume;
#pragma GCC ivdep
  for (std::size_t p = 0; p < kLanes; ++p) {
    const auto sigma = [&r, p](std::size_t i, std::size_t k) {
      return r.cauchy_MPa[material::kVoigtIndex[i][k]][p];
    };
    const double pressure = (sigma(0, 0) + sigma(1, 1) + sigma(2, 2)) / 3.0;
    const double volume = j_bar * volume0[p];
#pragma GCC unroll 3
    for (std::size_t i = 0; i < 3; ++i) {
#pragma GCC unroll 3
      for (std::size_t j = 0; j < 3; ++j) {
        double w = 0.0;
#pragma GCC unroll 3
        for (std::size_t k = 0; k < 3; ++k) {
          const double dev = sigma(i, k) - (i == k ? pressure : 0.0);
          w += dev * inverse_transpose[3 * k + j][p];
        }
        W[3 * i + j][p] = volume * w;
      }
    }
    pressure_volume[p] = pressure * volume;
  }
  double pressure_sum = 0.0;
  for (std::size_t p = 0; p < kLanes; ++p) {
    pressure_sum += pressure_volume[p];
  }
  const double mean_pressure = pressure_sum / g.volume_mm3;
  // The points' terms of every force component in packed loops first, then each component's
  // sum over the points in order: fused, GCC made the products scalar too.
  std::array<Lanes, 24> terms;
  for (std::size_t a = 0; a < 8; ++a) {
    for (std::size_t i = 0; i < 3; ++i) {
      Lanes& t = terms[3 * a + i];
#pragma GCC ivdep
      for (std::size_t p = 0; p < kLanes; ++p) {
        t[p] = W[3 * i][p] * dN[a][0][p] + W[3 * i + 1][p] * dN[a][1][p] +
               W[3 * i + 2][p] * dN[a][2][p];
      }
    }
  }
  for (std::size_t a = 0; a < 8; ++a) {
    for (std::size_t i = 0; i < 3; ++i) {
      double f = 0.0;
      for (std::size_t p = 0; p < kLanes; ++p) {
        f += terms[3 * a + i][p];
      }
      force[a](static_cast<int>(i)) = f + mean_pressure * g.b[a](static_cast<int>(i));
    }
  }
}

/// Stage 5: what the element reports of its points: the volume-mean stress, the largest
/// damage, stretch and wave speed, whether any failed.
struct PointSummary {
  Mat3 cauchy_MPa;
  double damage = 0.0;
  double max_stretch = 0.0;
  bool failed = false;
  double wave_speed_mm_per_ms = 0.0;
};

[[gnu::always_inline]] inline PointSummary
summarise_points(const material::LaneResponse& r, const Lanes& volume0, double volume_mm3) {
  PointSummary out;
  std::array<double, 6> mean{};
  for (std::size_t k = 0; k < 6; ++k) {
    for (std::size_t p = 0; p < kLanes; ++p) {
      mean[k] += volume0[p] * r.cauchy_MPa[k][p];
    }
  }
  out.cauchy_MPa << mean[0], mean[5], mean[4], mean[5], mean[1], mean[3], mean[4], mean[3], mean[2];
  out.cauchy_MPa /= volume_mm3;
  for (std::size_t p = 0; p < kLanes; ++p) {
    out.damage = std::max(out.damage, r.damage[p]);
    out.max_stretch = std::max(out.max_stretch, r.max_stretch[p]);
    out.failed = out.failed || r.failed[p];
    out.wave_speed_mm_per_ms = std::max(out.wave_speed_mm_per_ms, r.wave_speed_mm_per_ms[p]);
  }
  return out;
}

} // namespace

bool ElementSet::packed_lanes(std::size_t e, const material::LaneKinematics& k,
                              material::LaneResponse& r) {
  // One interleaved group at states_.offset(e): a batch's elements, or an element's points.
  const auto material = static_cast<std::size_t>(elements_[e].material);
  const std::size_t factors = element_level_[e] * materials_.size() + material;
  return material::update_lanes(materials_[material], step_factors_[factors].prony, k,
                                states_.start_of(e), states_.step_of(e), r);
}

void ElementSet::prepare_packed(std::size_t i, std::size_t count, PackedLanes& run) const {
  run.first_item = i;
  run.count = count;
  std::array<tensor::LaneMatrix, tensor::kLaneGroups> F; // the identity for a batch not ready
  for (std::size_t slot = 0; slot < count; ++slot) {
    const std::size_t first = states_.work()[i + slot].first;
    bool eroded = false;
    for (std::size_t l = 0; l < kLanes; ++l) {
      eroded = eroded || eroded_[first + l] != 0;
    }
    // 1. The nodes' current and reference coordinates and velocities, lane by lane.
    // 2. Gradients, volumes and F; a lane eroded or inverted goes to element_force.
    run.ready[slot] = !eroded;
    if (!eroded) {
      gather_batch(first, run.nodes[slot]);
      run.ready[slot] = batch_kinematics(run.nodes[slot], run.gradients[slot]);
    }
    F[slot] = run.ready[slot] ? run.gradients[slot].F : kIdentityLanes;
  }
  // 3a. The law's kinematics of the batches' F, their eigen-decompositions interleaved.
  std::array<bool, tensor::kLaneGroups> valid{};
  material::lane_kinematics(std::span(F.data(), count), std::span(run.kinematics.data(), count),
                            std::span(valid.data(), count));
  for (std::size_t slot = 0; slot < count; ++slot) {
    run.ready[slot] = run.ready[slot] && valid[slot];
  }
}

bool ElementSet::packed_forces(std::size_t first, const PackedLanes& run, std::size_t slot,
                               double material_dt_ms, double& stable) {
  if (!run.ready[slot]) {
    return false;
  }
  const Controls& c = controls_;
  const auto material = static_cast<std::size_t>(elements_[first].material);
  prefetch_batch(first + kLanes, material);
  const BatchNodes& n = run.nodes[slot];
  const BatchKinematics& k = run.gradients[slot];
  // 3. The packed law.
  material::LaneResponse r;
  if (!packed_lanes(first, run.kinematics[slot], r)) {
    return false;
  }
  // 4. Stress forces, divergence and sum |b_a|^2; a non-finite stress goes to element_force.
  BatchForces f;
  if (!stress_forces(r, n, k, f)) {
    return false;
  }
  // 5. Bulk viscosity, the hourglass coefficient and the stable step.
  Lanes density;
  for (std::size_t l = 0; l < kLanes; ++l) {
    density[l] = density_[first + l];
  }
  const bool viscous = c.hourglass_form == HourglassForm::viscous;
  bulk_and_step(c, viscous, material_dt_ms, n, k, r, density, f);
  // 6. FB hourglass control (the stiffness form's stresses carried in hourglass_stress_).
  std::array<Lanes, 12> hourglass{};
  if (!viscous) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      for (std::size_t m = 0; m < 12; ++m) {
        hourglass[m][l] = hourglass_stress_[first + l][m];
      }
    }
  }
  hourglass_forces(viscous, n, k, hourglass, f);
  if (!viscous) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      for (std::size_t m = 0; m < 12; ++m) {
        hourglass_stress_[first + l][m] = hourglass[m][l];
      }
    }
  }
  // 7. Each element's forces, energies, stress and damage; erosion; the stable step.
  for (std::size_t l = 0; l < kLanes; ++l) {
    const std::size_t e = first + l;
    for (std::size_t a = 0; a < 8; ++a) {
      element_force_[e][a] = Vec3(f.force[a][0][l], f.force[a][1][l], f.force[a][2][l]);
    }
    element_energy_[e] += material_dt_ms * f.stress_power[l];
    element_bulk_power_[e] = f.bulk_power[l];
    element_hourglass_power_[e] = f.hourglass_power[l];
    stress_[e] = lane_tensor(r.cauchy_MPa, l);
    damage_[e] = r.damage[l];
    max_stretch_[e] = r.max_stretch[l];
    if (r.max_stretch[l] >= erosion_stretch_[e]) { // the law's failure test at the size
      eroded_[e] = 2;
      element_force_[e].fill(Vec3::Zero());
      element_step_[e] = std::numeric_limits<double>::infinity();
      continue;
    }
    element_step_[e] = f.step[l];
    stable = std::min(stable, f.step[l]);
  }
  return true;
}

void ElementSet::prefetch_batch(std::size_t next, std::size_t material) const {
  // The next batch's state, forces, stresses, hourglass stresses, energies and densities,
  // streams the hardware prefetcher loses among the dozen the element loop walks: asked for a
  // batch ahead (the density and energy loads were the packed element's two largest stalls).
  if (next + kLanes <= elements_.size()) {
    const std::size_t size = material::state_layout(materials_[material]).size();
    prefetch_lines(states_.start_of(next), kLanes * size * sizeof(double), false);
    prefetch_lines(states_.step_of(next), kLanes * size * sizeof(double), true);
    prefetch_lines(&element_force_[next], kLanes * sizeof(element_force_[0]), true);
    prefetch_lines(&stress_[next], kLanes * sizeof(Mat3), true);
    prefetch_lines(&hourglass_stress_[next], kLanes * sizeof(hourglass_stress_[0]), true);
    prefetch_lines(&element_energy_[next], kLanes * sizeof(double), true);
    prefetch_lines(&density_[next], kLanes * sizeof(double), false);
  }
}

void ElementSet::gather_batch(std::size_t first, BatchNodes& n) const {
  // The reference gradient is recomputed from the reference nodes (the same bits as
  // reference_, hex8_gradient_lanes being hex8_gradient lane by lane): cached node reads
  // instead of a 200-byte stream per element.
  const Vec3* x_reference = x0_->data(); // the arrays' starts held once for the batch
  const Vec3* x_now = x_->data();
  const Vec3* v_now = v_->data();
  for (std::size_t l = 0; l < kLanes; ++l) {
    const ElementRef& ref = elements_[first + l];
    for (std::size_t a = 0; a < 8; ++a) {
      const auto node = static_cast<std::size_t>(ref.nodes[a]);
      for (std::size_t d = 0; d < 3; ++d) {
        n.x[a][d][l] = x_now[node](static_cast<int>(d));
        n.v[a][d][l] = v_now[node](static_cast<int>(d));
        n.X[a][d][l] = x_reference[node](static_cast<int>(d));
      }
    }
  }
}

void ElementSet::prepare_selective(std::size_t first, std::size_t count,
                                   SelectiveLanes& run) const {
  run.first = first;
  run.count = count;
  gradients_in_lanes(first, count, run.gradients);
  // 1. F at each point; 2. F-bar and F^-T, element by element (an inverted point: no slot).
  std::array<tensor::LaneMatrix, kLanes> F_bar;
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t e = first + i;
    run.slot[i] = -1;
    if (eroded_[e] != 0 || states_.storage(e) != ElementStates::Storage::point_lanes ||
        !(run.gradients[i].volume_mm3 > 0.0)) {
      continue;
    }
    Nodes8 x;
    for (std::size_t a = 0; a < 8; ++a) {
      x[a] = x_->data()[elements_[e].nodes[a]];
    }
    const LaneNodes& dN =
        quadrature_lanes_[static_cast<std::size_t>(elements_[e].quadrature)].dN_dX;
    const double j_bar = run.gradients[i].volume_mm3 / reference_[e].volume_mm3;
    if (f_bar(point_gradients(x, dN), j_bar, F_bar[n], run.inverse_transpose[n])) {
      run.slot[i] = static_cast<int>(n++);
    }
  }
  // 3a. The law's kinematics of every prepared element, their eigen-decompositions interleaved.
  std::array<bool, kLanes> valid{};
  material::lane_kinematics(std::span(F_bar.data(), n), std::span(run.kinematics.data(), n),
                            std::span(valid.data(), n));
  for (std::size_t i = 0; i < count; ++i) {
    if (run.slot[i] >= 0 && !valid[static_cast<std::size_t>(run.slot[i])]) {
      run.slot[i] = -1;
    }
  }
}

bool ElementSet::packed_selective(std::size_t e, const Hex8Gradient& g, const SelectiveLanes& run,
                                  StressForces& out) {
  static_assert(kLanes == 8, "a selective element's eight points fill one packed batch");
  const int slot = run.slot[e - run.first];
  if (slot < 0) {
    return false; // an inverted point or a kinematics out of the packed law's range
  }
  const auto q = static_cast<std::size_t>(elements_[e].quadrature);
  const LaneNodes& dN = quadrature_lanes_[q].dN_dX; // dN[a][j][p]
  const Lanes& volume0 = quadrature_lanes_[q].volume_mm3;
  // Streams the hardware prefetcher loses among those the element loop walks: the quadrature
  // and reference gradient (1.7 kB) of the element a run ahead, which prepare_selective reads
  // then, and the next element's states.
  if (const std::size_t ahead = e + kLanes;
      ahead < elements_.size() && elements_[ahead].quadrature >= 0) {
    prefetch_lines(&quadrature_lanes_[static_cast<std::size_t>(elements_[ahead].quadrature)],
                   sizeof(LaneQuadrature), false);
    prefetch_lines(&reference_[ahead], sizeof(Hex8Gradient), false);
  }
  if (e + 1 < elements_.size()) {
    if (states_.storage(e + 1) == ElementStates::Storage::point_lanes) {
      const std::size_t size =
          kLanes * material::state_layout(materials_[elements_[e + 1].material]).size();
      prefetch_lines(states_.start_of(e + 1), size * sizeof(double), false);
      prefetch_lines(states_.step_of(e + 1), size * sizeof(double), true);
    }
  }
  const double j_bar = g.volume_mm3 / reference_[e].volume_mm3;
  // 3. The packed law at the eight points (a non-finite stress goes to law_update).
  material::LaneResponse r;
  if (!packed_lanes(e, run.kinematics[static_cast<std::size_t>(slot)], r)) {
    return false;
  }
  for (std::size_t k = 0; k < 6; ++k) {
    for (std::size_t p = 0; p < kLanes; ++p) {
      if (!std::isfinite(r.cauchy_MPa[k][p])) {
        return false;
      }
    }
  }
  // 4. The nodal forces; 5. the element's stress, damage, stretch and wave speed.
  selective_forces_lanes(r, run.inverse_transpose[static_cast<std::size_t>(slot)], j_bar, volume0,
                         dN, g, out.force);
  const PointSummary s = summarise_points(r, volume0, reference_[e].volume_mm3);
  out.cauchy_MPa = s.cauchy_MPa;
  out.damage = s.damage;
  out.max_stretch = s.max_stretch;
  out.failed = s.failed;
  out.wave_speed_mm_per_ms = s.wave_speed_mm_per_ms;
  out.hourglass_wave_speed_mm_per_ms = 0.0;
  out.packed = true;
  return true;
}

} // namespace dermadyn::solver
