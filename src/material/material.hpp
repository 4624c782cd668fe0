#pragma once
/// @file material.hpp
/// The closed set of laws as one value type, and uniform access to them.

#include "material/linear_viscoelastic.hpp"
#include "material/ogden_prony.hpp"
#include "material/qlv_ogden_damage.hpp"

#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace dermadyn::material {

using Material = std::variant<QlvOgdenDamage, OgdenProny, LinearViscoelastic>;

/// The law's key in a material file: qlv-ogden-damage, ogden-prony, linear-viscoelastic.
[[nodiscard]] std::string_view law_key(const Material& m);
/// The parameter set's name (e.g. skin-average).
[[nodiscard]] const std::string& name(const Material& m);
[[nodiscard]] const StateLayout& state_layout(const Material& m);
[[nodiscard]] double density_g_per_mm3(const Material& m);
/// Dispatches to the law's update.
[[nodiscard]] Response update(const Material& m, const tensor::Mat3& F, double dt_ms,
                              std::span<const double> state_old, std::span<double> state_new);
/// What a law needs of dt that is the same for every point of a material: the Prony factors
/// (computed once per material and cycle by the solver).
struct StepFactors {
  double dt_ms = 0.0;
  std::vector<PronyFactors> prony;
};
[[nodiscard]] StepFactors step_factors(const Material& m, double dt_ms);
/// The update with shared step factors; bit for bit the same as update(m, F, dt, ...).
[[nodiscard]] Response update(const Material& m, const tensor::Mat3& F, const StepFactors& f,
                              std::span<const double> state_old, std::span<double> state_new);

/// A copy of `m` with another Poisson ratio (Ogden laws) — the driver's --poisson override.
/// Throws InvalidParameter for a law without one or a value out of range.
[[nodiscard]] Material with_poisson_ratio(const Material& m, double nu);

/// Names of the built-in parameter sets.
[[nodiscard]] std::vector<std::string> builtin_names();
/// A built-in set by name; throws std::out_of_range listing the known names.
[[nodiscard]] Material builtin(std::string_view name);

} // namespace dermadyn::material

namespace dermadyn::material {
/// True when the law's erosion switch is on (only the skin law has one).
[[nodiscard]] bool erodes(const Material& m);
/// The largest principal stretch at which an element of characteristic size
/// `element_size_mm` (the cube root of its reference volume) erodes: the damage law's failure
/// stretch for that size (StretchDamage::failure_stretch); infinity for a law that does not
/// erode.
[[nodiscard]] double erosion_stretch(const Material& m, double element_size_mm);
/// No material normal in the law's state.
inline constexpr std::size_t kNoNormal = static_cast<std::size_t>(-1);
/// Offset of the material normal N (3 doubles, reference frame) in the law's state, or
/// kNoNormal: the transversely isotropic skin has one, the isotropic laws none.
[[nodiscard]] std::size_t normal_offset(const Material& m);
} // namespace dermadyn::material
