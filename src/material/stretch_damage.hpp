#pragma once
/// @file stretch_damage.hpp
/// Irreversible damage on the largest principal stretch reached so far (reference data, ch. 5):
///   D = D1 (lam - lam*) + D2 (lam - lam*)^2  for lam > lam*,  0 otherwise,  clamped to [0, 1];
/// the point fails (the element may be eroded) when lam reaches the failure stretch lam_f.

#include "material/parameter.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace dermadyn::material {

/// A mesh-size regularisation of the failure stretch, as LS-DYNA's LCREGD curve
/// (*MAT_ADD_EROSION): an element of characteristic size h (the cube root of its reference
/// volume) fails at the strain (lam_f - 1) f(h), f interpolated linearly in the table and held
/// at its end values. Calibrated on the dogbone at several meshes so that its gauge stretch at
/// failure is lam_f whatever the mesh (scripts/fit_size_regularisation.py). Empty: no
/// regularisation, every element fails at lam_f.
struct SizeRegularisation {
  std::vector<double> element_size_mm; ///< increasing, > 0
  std::vector<double> factor;          ///< > 0, one per size
};

struct StretchDamageParameters {
  double d1;
  double d2;
  double initiation_stretch;
  double failure_stretch;
  SizeRegularisation size_regularisation = {};
};

namespace damage_spec {
inline constexpr double inf = std::numeric_limits<double>::infinity();
inline constexpr ParamSpec d1{
    "damage.d1", "-", 0.0, Bound::closed, inf, Bound::open, "linear damage coefficient D1"};
inline constexpr ParamSpec d2{
    "damage.d2", "-", 0.0, Bound::closed, inf, Bound::open, "quadratic damage coefficient D2"};
inline constexpr ParamSpec initiation{"damage.initiation_stretch",
                                      "-",
                                      1.0,
                                      Bound::closed,
                                      10.0,
                                      Bound::open,
                                      "damage initiation stretch lam* (max tangent stiffness)"};
inline constexpr ParamSpec size{"damage.size_regularisation.element_size_mm",
                                "mm",
                                0.0,
                                Bound::open,
                                inf,
                                Bound::open,
                                "element size h (cube root of its volume) of a regularisation row"};
inline constexpr ParamSpec factor{"damage.size_regularisation.factor",
                                  "-",
                                  0.0,
                                  Bound::open,
                                  inf,
                                  Bound::open,
                                  "factor f(h) on the failure strain lam_f - 1 at that size"};
inline constexpr ParamSpec failure{"damage.failure_stretch",
                                   "-",
                                   1.0,
                                   Bound::open,
                                   10.0,
                                   Bound::open,
                                   "failure stretch lam_f (lam_UTS): the element erodes there"};
} // namespace damage_spec

/// A validated damage function. Immutable after construction.
class StretchDamage {
public:
  /// Throws InvalidParameter for values out of range or lam_f <= lam*.
  explicit StretchDamage(StretchDamageParameters parameters);
  [[nodiscard]] const StretchDamageParameters& parameters() const { return p_; }
  /// D at a largest-stretch-so-far `max_stretch`. Inline: the packed law (law_lanes.cpp) calls
  /// it per lane, so both paths evaluate this one expression.
  [[nodiscard]] double damage(double max_stretch) const {
    const double x = max_stretch - p_.initiation_stretch;
    return x > 0.0 ? std::clamp(p_.d1 * x + p_.d2 * x * x, 0.0, 1.0) : 0.0;
  }
  [[nodiscard]] bool failed(double max_stretch) const { return max_stretch >= p_.failure_stretch; }
  /// The stretch at which an element of characteristic size `element_size_mm` fails: lam_f,
  /// or with a size regularisation 1 + (lam_f - 1) f(h).
  [[nodiscard]] double failure_stretch(double element_size_mm) const;
  [[nodiscard]] bool regularised() const { return !p_.size_regularisation.factor.empty(); }

private:
  StretchDamageParameters p_;
};

} // namespace dermadyn::material
