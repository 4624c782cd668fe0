#pragma once
/// @file law_lanes.hpp
/// The laws' update for tensor::kLanes points at once, packed: the solver's kernel for batches
/// of one-point elements and for the eight points of a selective element. Covered: the skin
/// law (QlvOgdenDamage) and the sub-tissue law (OgdenProny, both volumetric forms). The same
/// equations as their `update`; the eigen-decomposition of C is the Jacobi one of
/// tensor/lanes.hpp, so the stresses agree with the point laws to rounding (about 1e-13 of
/// |sigma|), not to the bit.

#include "material/material.hpp"
#include "material/prony.hpp"
#include "tensor/lanes.hpp"

#include <span>

namespace dermadyn::material {

/// Voigt index (xx, yy, zz, yz, xz, xy) of entry (i, j).
inline constexpr std::array<std::array<std::size_t, 3>, 3> kVoigtIndex{
    {{0, 5, 4}, {5, 1, 3}, {4, 3, 2}}};

/// What the solver takes from each lane (the fields of Response it uses).
struct LaneResponse {
  tensor::LaneSymmetric cauchy_MPa; ///< Voigt xx, yy, zz, yz, xz, xy
  tensor::Lanes wave_speed_mm_per_ms;
  tensor::Lanes hourglass_wave_speed_mm_per_ms; ///< 0: the wave speed (Response's convention)
  tensor::Lanes damage;
  tensor::Lanes max_stretch;
  std::array<bool, tensor::kLanes> failed;
};

/// What the laws take from F at each lane (principal_kinematics): J = det F, ln J, the squared
/// principal stretches c_k and directions N_k of C = F^T F, ln lambda_k and R = F U^-1.
struct LaneKinematics {
  tensor::Lanes J;
  tensor::Lanes log_J;
  std::array<tensor::Lanes, 3> c;
  std::array<tensor::Lanes, 3> log_stretch;
  tensor::LaneMatrix N; ///< N[3 i + k]: component i of principal direction k
  tensor::LaneMatrix R;
};

/// The kinematics of F.size() batches (k and valid of the same size), their
/// eigen-decompositions interleaved (tensor::eigen_symmetric_groups): batch b's are the same
/// bits as alone. valid[b] is false where a lane of batch b is inverted or non-finite, or its
/// eigen-decomposition did not converge; k[b] is then unspecified.
void lane_kinematics(std::span<const tensor::LaneMatrix> F, std::span<LaneKinematics> k,
                     std::span<bool> valid);

/// Whether update_lanes covers this law.
[[nodiscard]] bool has_lanes(const Material& m);

/// A lane group's states, interleaved: component v of lane l at group[v * kLanes + l], so the
/// packed kernels load and store whole lanes. A group of states of `size` doubles takes
/// kLanes * size doubles.
[[nodiscard]] constexpr std::size_t lane_state_index(std::size_t v, std::size_t lane) {
  return v * tensor::kLanes + lane;
}
/// Lane `lane`'s state (state.size() doubles) out of an interleaved group, and back in.
void lane_state_get(const double* group, std::size_t lane, std::span<double> state);
void lane_state_set(double* group, std::size_t lane, std::span<const double> state);

/// Advances kLanes points of law `m` whose states are one interleaved group (lane_state_index)
/// at state_old / state_new: F[3 i + j][l] = F(i, j) of lane l, `factors` the Prony factors of
/// this step (StepFactors::prony). Returns false, with state_new and `out` unspecified, if the
/// law is not covered (has_lanes) or any lane is outside what the packed kernel covers: det F
/// <= 0 or non-finite, an exponent out of the range of exp_in_range, an eigen-decomposition
/// that did not converge. The caller then runs the point law
/// (material::update) on those points, which reports the error or covers the case. Prony terms
/// with g = 0 are neither read nor written: their history stays at its initial value.
[[nodiscard]] bool update_lanes(const Material& m, std::span<const PronyFactors> factors,
                                const tensor::LaneMatrix& F, const double* state_old,
                                double* state_new, LaneResponse& out);
/// update_lanes from F's kinematics, computed by lane_kinematics (and valid there): the same
/// bits as from F.
[[nodiscard]] bool update_lanes(const Material& m, std::span<const PronyFactors> factors,
                                const LaneKinematics& k, const double* state_old, double* state_new,
                                LaneResponse& out);

} // namespace dermadyn::material
