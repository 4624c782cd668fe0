#pragma once
/// @file qlv_ogden_damage_block.hpp
/// Batch update of a block of skin points stored as structure of arrays: the solver's layer
/// over the per-point law. The Prony factors depend on dt only and are computed once per block.

#include "material/qlv_ogden_damage.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace dermadyn::material {

/// A block of `size()` points of one QlvOgdenDamage material. Deformation gradients and
/// results are structure of arrays (one vector per component); each point's internal state
/// is contiguous (point-major, state_layout().size() doubles per point).
class QlvOgdenDamageBlock {
public:
  QlvOgdenDamageBlock(const QlvOgdenDamage& law, std::size_t points);

  [[nodiscard]] std::size_t size() const { return points_; }
  /// F(r, c) of every point: deformation_gradient[3 r + c][point].
  std::array<std::vector<double>, 9> deformation_gradient;
  /// Cauchy stress, Voigt order (xx, yy, zz, yz, xz, xy), MPa.
  std::array<std::vector<double>, 6> cauchy_MPa;
  std::vector<double> wave_speed_mm_per_ms;
  std::vector<double> damage;
  std::vector<std::uint8_t> failed;
  std::vector<std::uint8_t> drucker_stable;

  /// Advances every point over dt (ms): state_old -> state_new, then swaps them so that the
  /// block is ready for the next step. Throws std::domain_error naming the point whose
  /// det F <= 0.
  void update(double dt_ms);
  /// State of point i at the end of the last update.
  [[nodiscard]] std::span<const double> state(std::size_t i) const;

private:
  const QlvOgdenDamage* law_; // not owned; must outlive the block
  std::size_t points_;
  std::size_t state_size_;
  std::vector<double> state_old_;
  std::vector<double> state_new_;
  std::vector<PronyFactors> factors_;
};

} // namespace dermadyn::material
