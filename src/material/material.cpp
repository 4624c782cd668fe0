#include "material/material.hpp"

#include <fmt/format.h>
#include <limits>

namespace dermadyn::material {
namespace {

template <class... F> struct Overload : F... { using F::operator()...; };
/// Spelled out for compilers without C++20 aggregate deduction (clang 14, the fuzz build).
template <class... F> Overload(F...) -> Overload<F...>;

} // namespace

std::string_view law_key(const Material& m) {
  return std::visit(Overload{[](const QlvOgdenDamage& skin) {
                               return skin.through_thickness() != nullptr ? "qlv-ogden-ti-damage"
                                                                          : "qlv-ogden-damage";
                             },
                             [](const OgdenProny&) { return "ogden-prony"; },
                             [](const LinearViscoelastic&) { return "linear-viscoelastic"; }},
                    m);
}

const std::string& name(const Material& m) {
  return std::visit([](const auto& law) -> const std::string& { return law.parameters().name; }, m);
}

const StateLayout& state_layout(const Material& m) {
  return std::visit([](const auto& law) -> const StateLayout& { return law.state_layout(); }, m);
}

double density_g_per_mm3(const Material& m) {
  return std::visit([](const auto& law) { return law.parameters().density_g_per_mm3; }, m);
}

Response update(const Material& m, const tensor::Mat3& F, double dt_ms,
                std::span<const double> state_old, std::span<double> state_new) {
  return std::visit([&](const auto& law) { return law.update(F, dt_ms, state_old, state_new); }, m);
}

StepFactors step_factors(const Material& m, double dt_ms) {
  return std::visit(Overload{[&](const LinearViscoelastic&) {
                               return StepFactors{dt_ms, {}};
                             },
                             [&](const auto& law) {
                               return StepFactors{dt_ms, law.core().prony().all_factors(dt_ms)};
                             }},
                    m);
}

Response update(const Material& m, const tensor::Mat3& F, const StepFactors& f,
                std::span<const double> state_old, std::span<double> state_new) {
  return std::visit(
      Overload{[&](const LinearViscoelastic& law) {
                 return law.update(F, f.dt_ms, state_old, state_new);
               },
               [&](const auto& law) { return law.update(F, f.prony, state_old, state_new); }},
      m);
}

Material with_poisson_ratio(const Material& m, double nu) {
  return std::visit(Overload{[nu](const LinearViscoelastic&) -> Material {
                               throw InvalidParameter(
                                   "poisson_ratio",
                                   "a law with a Poisson ratio (qlv-ogden-damage or "
                                   "ogden-prony); linear-viscoelastic takes bulk_modulus_MPa",
                                   format_number(nu));
                             },
                             [nu](const auto& law) -> Material {
                               auto p = law.parameters();
                               p.ogden.poisson_ratio = nu;
                               return std::decay_t<decltype(law)>(std::move(p));
                             }},
                    m);
}

} // namespace dermadyn::material

namespace dermadyn::material {
bool erodes(const Material& m) {
  const auto* skin = std::get_if<QlvOgdenDamage>(&m);
  return skin != nullptr && skin->parameters().switches.erosion;
}

double erosion_stretch(const Material& m, double element_size_mm) {
  const auto* skin = std::get_if<QlvOgdenDamage>(&m);
  return erodes(m) ? skin->damage_law().failure_stretch(element_size_mm)
                   : std::numeric_limits<double>::infinity();
}

std::size_t normal_offset(const Material& m) {
  const auto* skin = std::get_if<QlvOgdenDamage>(&m);
  return skin != nullptr && skin->through_thickness() != nullptr ? skin->normal_offset()
                                                                 : kNoNormal;
}
} // namespace dermadyn::material
