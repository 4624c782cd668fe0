#pragma once
/// @file qlv_ogden_damage.hpp
/// The human-skin law of the reference data (ch. 5 and 6): compressible Ogden inside Fung's
/// QLV (Prony series), times (1 - D) with irreversible stretch-based damage, failing at the
/// failure stretch. Switches as in the published user material: viscoelasticity, damage and
/// erosion on/off. A pure function of (parameters, F at step end, dt, state at step start).

#include "material/qlv_ogden.hpp"
#include "material/response.hpp"
#include "material/stretch_damage.hpp"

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
};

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
  StateLayout layout_;
  std::size_t max_stretch_at_;
};

} // namespace dermadyn::material
