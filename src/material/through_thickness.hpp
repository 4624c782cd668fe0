#pragma once
/// @file through_thickness.hpp
/// The skin's through-thickness compression term (docs/theory.md, "Transversely isotropic
/// skin"): an energy in the stretch along the skin's reference normal N,
///   lam_N = |F N| = sqrt(N . C N),
///   W_N = (mu / a) (lam_N^a - 1) - mu ln lam_N   for lam_N < 1,  0 otherwise,
/// so W_N, its gradient and the stress vanish at lam_N = 1 (C^1). Its Kirchhoff stress is
///   tau_N = lam_N W_N'(lam_N) a a^T = mu (lam_N^a - 1) a a^T,   a = F N / lam_N,
/// and its stiffness along a, d tau_N / d ln lam_N = mu a lam_N^a (at lam_N = 1: mu a; the
/// table-10 values have mu a < 0: it softens compression along N). It depends on F only through
/// C N, so it is objective; it is the 1-D form of one Ogden term of the compression pair of the
/// reference data (ch. 6, table 10) acting on lam_N alone.

#include "material/parameter.hpp"
#include "material/prony.hpp"
#include "tensor/tensor.hpp"

namespace dermadyn::material {

struct ThroughThicknessParameters {
  double mu_MPa;
  double alpha;
};

namespace through_thickness_spec {
inline constexpr ParamSpec mu{"through_thickness.mu_MPa",
                              "MPa",
                              -10000.0,
                              Bound::open,
                              10000.0,
                              Bound::open,
                              "modulus of the compression term on lam_N = |F N| (any sign)",
                              true};
inline constexpr ParamSpec alpha{"through_thickness.alpha",
                                 "-",
                                 -100.0,
                                 Bound::closed,
                                 100.0,
                                 Bound::closed,
                                 "exponent of the compression term on lam_N",
                                 true};
} // namespace through_thickness_spec

/// The term's stress in the unrotated frame R^T sigma R (F = R U): the laws' frame.
struct ThroughThicknessStress {
  Voigt unrotated_cauchy_MPa;  ///< (xx, yy, zz, yz, xz, xy); zero when lam_N >= 1
  double normal_stiffness_MPa; ///< d sigma_N / d ln lam_N = mu a lam_N^a / J (0 when off)
};

/// A validated through-thickness term. Immutable after construction.
class ThroughThickness {
public:
  /// Throws InvalidParameter naming the key for a value out of range.
  explicit ThroughThickness(ThroughThicknessParameters parameters);
  [[nodiscard]] const ThroughThicknessParameters& parameters() const { return p_; }

  /// W_N (MPa = mJ/mm^3 of reference volume) at F for the unit reference normal N.
  [[nodiscard]] double energy_density(const tensor::Mat3& F, const tensor::Vec3& N) const;
  /// The stress of the term for U (the right stretch, symmetric), J = det F and the unit
  /// reference normal N: R^T sigma_N R = mu (lam_N^a - 1) (U N)(U N)^T / (lam_N^2 J).
  [[nodiscard]] ThroughThicknessStress stress(const tensor::Mat3& U, double J,
                                              const tensor::Vec3& N) const;

private:
  ThroughThicknessParameters p_;
};

} // namespace dermadyn::material
