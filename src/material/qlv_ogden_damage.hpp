#pragma once
/// @file qlv_ogden_damage.hpp
/// The human-skin law of the reference data (ch. 5 and 6): compressible Ogden inside Fung's
/// QLV (Prony series), times (1 - D) with irreversible stretch-based damage, failing at the
/// failure stretch. Switches as in the published user material: viscoelasticity, damage and
/// erosion on/off. A pure function of (parameters, F at step end, dt, state at step start).
/// With a through-thickness term (law key qlv-ogden-ti-damage) it is transversely isotropic
/// about the skin's normal N, a per-point material direction kept in the state ("normal",
/// reference frame, initially (0, 0, 1); the solver sets it from the model's material normals):
/// the term's stress joins the elastic stress inside the QLV convolution and is damaged with it.

#include "material/qlv_ogden.hpp"
#include "material/response.hpp"
#include "material/stretch_damage.hpp"
#include "material/through_thickness.hpp"

#include <optional>
#include <string>

namespace dermadyn::material {

/// The switches of the published user material.
struct QlvSwitches {
  bool viscoelastic = true; ///< Prony recurrence on; off: instantaneous elastic stress
  bool damage = true;       ///< (1 - D) factor on; off: D = 0 (max stretch still tracked)
  bool erosion = true;      ///< the solver erodes an element once it reports `failed`
};

struct QlvOgdenDamageParameters {
  std::string name;
  std::string source; ///< provenance: publication, table, or fit record
  double density_g_per_mm3;
  OgdenHillParameters ogden;
  PronyParameters prony;
  StretchDamageParameters damage;
  QlvSwitches switches;
  /// The through-thickness compression term (none: the isotropic law of table 9).
  std::optional<ThroughThicknessParameters> through_thickness = std::nullopt;
};

/// Name of the reference normal in the state of a law with a through-thickness term.
inline constexpr std::string_view kNormalState = "normal";

class QlvOgdenDamage {
public:
  /// Validates every parameter; throws InvalidParameter naming the key.
  explicit QlvOgdenDamage(QlvOgdenDamageParameters parameters);

  [[nodiscard]] const QlvOgdenDamageParameters& parameters() const { return p_; }
  [[nodiscard]] const QlvOgden& core() const { return core_; }
  [[nodiscard]] const StretchDamage& damage_law() const { return damage_; }
  /// elastic_stress_unrotated_MPa (6), prony_h1..n_MPa (6 each), max_stretch (1, initial 1).
  [[nodiscard]] const StateLayout& state_layout() const { return layout_; }
  /// Offset of the largest principal stretch so far in the state.
  [[nodiscard]] std::size_t max_stretch_offset() const { return max_stretch_at_; }
  /// The through-thickness term, or nullptr for the isotropic law.
  [[nodiscard]] const ThroughThickness* through_thickness() const {
    return through_thickness_ ? &*through_thickness_ : nullptr;
  }
  /// Offset of the reference normal N (3 doubles) in the state; only with a through-thickness
  /// term.
  [[nodiscard]] std::size_t normal_offset() const { return normal_at_; }

  /// One step to deformation gradient F over dt (ms). `state_old` and `state_new` have
  /// state_layout().size() entries and must not overlap. Throws std::domain_error if det F <= 0.
  [[nodiscard]] Response update(const tensor::Mat3& F, double dt_ms,
                                std::span<const double> state_old,
                                std::span<double> state_new) const;

  /// The same step with the Prony factors of this dt already computed (batch loops).
  [[nodiscard]] Response update(const tensor::Mat3& F, std::span<const PronyFactors> factors,
                                std::span<const double> state_old,
                                std::span<double> state_new) const;

private:
  template <class FactorOf>
  Response step(const tensor::Mat3& F, std::span<const double> state_old,
                std::span<double> state_new, FactorOf&& factor_of) const;

  QlvOgdenDamageParameters p_;
  QlvOgden core_;
  StretchDamage damage_;
  std::optional<ThroughThickness> through_thickness_;
  StateLayout layout_;
  std::size_t max_stretch_at_;
  std::size_t normal_at_ = 0;
};

} // namespace dermadyn::material
