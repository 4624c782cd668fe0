#pragma once
/// @file prony.hpp
/// Fung's quasi-linear viscoelasticity with a Prony series (reference data, ch. 5):
///   sigma(t) = int_0^t G(t - s) d sigma_e(s)/ds ds,   G(t) = G_inf + sum_i G_i exp(-beta_i t),
///   G_inf = 1 - sum_i G_i.
/// Split sigma = G_inf sigma_e + sum_i h_i. Over a step dt, with sigma_e varying linearly in
/// time (exact for the piecewise-linear histories of the point driver), each h_i obeys exactly
///   h_i(n+1) = exp(-beta_i dt) h_i(n) + G_i (1 - exp(-beta_i dt)) / (beta_i dt)
///              * (sigma_e(n+1) - sigma_e(n)).

#include "material/parameter.hpp"

#include <Eigen/Dense>
#include <limits>
#include <span>
#include <vector>

namespace dermadyn::material {

/// One relaxation term: weight G_i of the reduced relaxation function and its rate beta_i.
struct PronyTerm {
  double g;
  double beta_per_ms;
};

struct PronyParameters {
  std::vector<PronyTerm> terms;
};

namespace prony_spec {
inline constexpr ParamSpec g{"prony.g",
                             "-",
                             0.0,
                             Bound::closed,
                             1.0,
                             Bound::closed,
                             "weight G_i of each Prony term of the reduced relaxation function"};
/// Declared in 1/s as published; stored in 1/ms (1 1/s = 1e-3 1/ms).
inline constexpr ParamSpec beta{"prony.beta_per_s",
                                "1/s",
                                0.0,
                                Bound::open,
                                std::numeric_limits<double>::infinity(),
                                Bound::open,
                                "decay rate beta_i of each Prony term"};
} // namespace prony_spec

/// Factors that advance one Prony term over one step.
struct PronyFactors {
  double decay;  ///< exp(-beta dt)
  double weight; ///< G (1 - exp(-beta dt)) / (beta dt)
};

/// Voigt (xx, yy, zz, yz, xz, xy) symmetric tensor.
using Voigt = Eigen::Matrix<double, 6, 1>;

/// A validated reduced relaxation function. Immutable after construction.
class PronySeries {
public:
  /// Throws InvalidParameter for G_i outside [0, 1], sum G_i > 1 or beta_i <= 0.
  explicit PronySeries(PronyParameters parameters);

  [[nodiscard]] const PronyParameters& parameters() const { return p_; }
  [[nodiscard]] int size() const { return static_cast<int>(p_.terms.size()); }
  /// G_inf = 1 - sum G_i.
  [[nodiscard]] double g_infinity() const { return g_inf_; }
  /// Reduced relaxation function G(t).
  [[nodiscard]] double relaxation(double t_ms) const;
  /// Factors of term i over a step dt >= 0 (dt = 0 gives decay 1, weight G_i).
  [[nodiscard]] PronyFactors factors(int i, double dt_ms) const;
  /// Factors of every term over dt.
  [[nodiscard]] std::vector<PronyFactors> all_factors(double dt_ms) const;

  /// Advances the hereditary terms (h_i, six components each, contiguous) from `h_old` to
  /// `h_new` for an elastic stress going from `sigma_e_old` to `sigma_e_new`, and returns
  /// G_inf sigma_e_new + sum h_i. `factor_of(i)` gives the PronyFactors of term i.
  template <class FactorOf>
  [[nodiscard]] Voigt advance(const Voigt& sigma_e_old, const Voigt& sigma_e_new,
                              std::span<const double> h_old, std::span<double> h_new,
                              FactorOf&& factor_of) const {
    const Voigt increment = sigma_e_new - sigma_e_old;
    Voigt total = g_inf_ * sigma_e_new;
    for (int i = 0; i < size(); ++i) {
      const PronyFactors f = factor_of(i);
      Eigen::Map<const Voigt> old_term(h_old.data() + 6 * i);
      Eigen::Map<Voigt> new_term(h_new.data() + 6 * i);
      new_term = f.decay * old_term + f.weight * increment;
      total += new_term;
    }
    return total;
  }

private:
  PronyParameters p_;
  double g_inf_;
};

} // namespace dermadyn::material
