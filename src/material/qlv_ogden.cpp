#include "material/qlv_ogden.hpp"

#include <fmt/format.h>

namespace dermadyn::material {

QlvOgden::QlvOgden(OgdenHill elastic, PronySeries prony, bool viscoelastic)
    : elastic_(std::move(elastic)), prony_(std::move(prony)), viscoelastic_(viscoelastic) {}

void QlvOgden::describe_state(StateLayout& layout) const {
  layout.add("elastic_stress_unrotated_MPa", 6, 0.0, false);
  for (int i = 0; i < prony_.size(); ++i) {
    layout.add(fmt::format("prony_h{}_MPa", i + 1), 6, 0.0, false);
  }
}

tensor::Mat3 rotate_to_current(const Voigt& unrotated, const tensor::Mat3& R) {
  return R * tensor::from_voigt(std::span<const double, 6>(unrotated.data(), 6)) * R.transpose();
}

} // namespace dermadyn::material
