#pragma once
/// @file ogden_prony.hpp
/// Sub-tissue law for adipose and muscle (reference data, ch. 7): Ogden inside QLV with a Prony
/// series, no damage and no failure. Two volumetric forms: `hill` (the skin law's compressible
/// Ogden, the Prony series on the whole stress) and `decoupled` (ogden_decoupled.hpp, as
/// LS-DYNA's MAT_077_O: the Prony series on the deviatoric Cauchy stress, the volumetric
/// K (J - 1) / J elastic), the form for nu near 0.5.

#include "material/ogden_decoupled.hpp"
#include "material/qlv_ogden.hpp"
#include "material/response.hpp"

#include <optional>
#include <string>

namespace dermadyn::material {

enum class Volumetric { hill, decoupled };

struct OgdenPronyParameters {
  std::string name;
  std::string source;
  double density_g_per_mm3;
  OgdenHillParameters ogden;
  PronyParameters prony;
  Volumetric volumetric = Volumetric::hill;
};

class OgdenProny {
public:
  /// Validates every parameter; throws InvalidParameter naming the key.
  explicit OgdenProny(OgdenPronyParameters parameters);

  [[nodiscard]] const OgdenPronyParameters& parameters() const { return p_; }
  [[nodiscard]] const QlvOgden& core() const { return core_; }
  /// elastic_stress_unrotated_MPa (6; decoupled: the deviatoric part), prony_h1..n_MPa (6
  /// each), max_stretch (1).
  [[nodiscard]] const StateLayout& state_layout() const { return layout_; }
  /// Offset of the largest principal stretch so far in the state.
  [[nodiscard]] std::size_t max_stretch_offset() const { return max_stretch_at_; }

  /// One step to F over dt (ms); same contract as QlvOgdenDamage::update.
  [[nodiscard]] Response update(const tensor::Mat3& F, double dt_ms,
                                std::span<const double> state_old,
                                std::span<double> state_new) const;

  /// The same step with the Prony factors of this dt already computed.
  [[nodiscard]] Response update(const tensor::Mat3& F, std::span<const PronyFactors> factors,
                                std::span<const double> state_old,
                                std::span<double> state_new) const;

private:
  template <class FactorOf>
  Response step(const tensor::Mat3& F, std::span<const double> state_old,
                std::span<double> state_new, FactorOf&& factor_of) const;

  OgdenPronyParameters p_;
  QlvOgden core_;
  std::optional<OgdenDecoupled> decoupled_; ///< set for Volumetric::decoupled
  StateLayout layout_;
  std::size_t max_stretch_at_;
};

} // namespace dermadyn::material
