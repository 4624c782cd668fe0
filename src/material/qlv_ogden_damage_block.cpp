#include "material/qlv_ogden_damage_block.hpp"

#include <stdexcept>
#include <string>

namespace dermadyn::material {

QlvOgdenDamageBlock::QlvOgdenDamageBlock(const QlvOgdenDamage& law, std::size_t points)
    : law_(&law), points_(points), state_size_(law.state_layout().size()) {
  for (auto& component : deformation_gradient) {
    component.assign(points, 0.0);
  }
  for (int d = 0; d < 3; ++d) {
    deformation_gradient[static_cast<std::size_t>(4 * d)].assign(points, 1.0);
  }
  for (auto& component : cauchy_MPa) {
    component.assign(points, 0.0);
  }
  wave_speed_mm_per_ms.assign(points, 0.0);
  damage.assign(points, 0.0);
  failed.assign(points, 0);
  drucker_stable.assign(points, 1);
  state_old_.resize(points * state_size_);
  state_new_.resize(points * state_size_);
  for (std::size_t i = 0; i < points; ++i) {
    law.state_layout().initialise(
        std::span<double>(state_old_).subspan(i * state_size_, state_size_));
  }
}

void QlvOgdenDamageBlock::update(double dt_ms) {
  const PronySeries& prony = law_->core().prony();
  factors_.resize(static_cast<std::size_t>(prony.size()));
  for (int t = 0; t < prony.size(); ++t) {
    factors_[static_cast<std::size_t>(t)] = prony.factors(t, dt_ms);
  }
  for (std::size_t i = 0; i < points_; ++i) {
    tensor::Mat3 F;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        F(r, c) = deformation_gradient[static_cast<std::size_t>(3 * r + c)][i];
      }
    }
    const auto old_state =
        std::span<const double>(state_old_).subspan(i * state_size_, state_size_);
    const auto new_state = std::span<double>(state_new_).subspan(i * state_size_, state_size_);
    Response r;
    try {
      r = law_->update(F, factors_, old_state, new_state);
    } catch (const std::domain_error& e) {
      throw std::domain_error("point " + std::to_string(i) + ": " + e.what());
    }
    cauchy_MPa[0][i] = r.cauchy_MPa(0, 0);
    cauchy_MPa[1][i] = r.cauchy_MPa(1, 1);
    cauchy_MPa[2][i] = r.cauchy_MPa(2, 2);
    cauchy_MPa[3][i] = r.cauchy_MPa(1, 2);
    cauchy_MPa[4][i] = r.cauchy_MPa(0, 2);
    cauchy_MPa[5][i] = r.cauchy_MPa(0, 1);
    wave_speed_mm_per_ms[i] = r.wave_speed_mm_per_ms;
    damage[i] = r.damage;
    failed[i] = r.failed ? 1 : 0;
    drucker_stable[i] = r.drucker_stable ? 1 : 0;
  }
  state_old_.swap(state_new_);
}

std::span<const double> QlvOgdenDamageBlock::state(std::size_t i) const {
  return std::span<const double>(state_old_).subspan(i * state_size_, state_size_);
}

} // namespace dermadyn::material
