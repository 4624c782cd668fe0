#pragma once
/// @file qlv_ogden_damage_lanes.hpp
/// The skin law (QlvOgdenDamage::update) for tensor::kLanes points at once, packed: the
/// solver's kernel for batches of one-point skin elements. Same equations as the point law;
/// the eigen-decomposition of C is the Jacobi one of tensor/lanes.hpp, so the stresses agree
/// with the point law to rounding (about 1e-14 relative), not to the bit.

#include "material/prony.hpp"
#include "material/qlv_ogden_damage.hpp"
#include "tensor/lanes.hpp"

#include <span>

namespace dermadyn::material {

/// Voigt index (xx, yy, zz, yz, xz, xy) of entry (i, j).
inline constexpr std::array<std::array<std::size_t, 3>, 3> kVoigtIndex{
    {{0, 5, 4}, {5, 1, 3}, {4, 3, 2}}};

/// What the solver takes from each lane.
struct LaneResponse {
  tensor::LaneSymmetric cauchy_MPa; ///< Voigt xx, yy, zz, yz, xz, xy
  tensor::Lanes wave_speed_mm_per_ms;
  tensor::Lanes damage;
  tensor::Lanes max_stretch;
  std::array<bool, tensor::kLanes> failed;
};

/// Advances kLanes points of `law` whose states are `stride` doubles apart (lane l at
/// state_old + l stride): F[3 i + j][l] = F(i, j) of lane l, `factors` the Prony factors of
/// this step (StepFactors::prony). Returns false, with state_new and `out` unspecified, if any
/// lane is outside what the packed kernel covers: det F <= 0 or non-finite, an exponent out of
/// the range of exp_in_range, a non-positive wave modulus, an eigen-decomposition that did not
/// converge. The caller then runs the point law (QlvOgdenDamage::update) on those points, which
/// reports the error or covers the case.
[[nodiscard]] bool update_lanes(const QlvOgdenDamage& law, std::span<const PronyFactors> factors,
                                const tensor::LaneMatrix& F, const double* state_old,
                                double* state_new, std::size_t stride, LaneResponse& out);

} // namespace dermadyn::material
