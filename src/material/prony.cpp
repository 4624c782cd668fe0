#include "material/prony.hpp"

#include <cmath>
#include <fmt/format.h>

namespace dermadyn::material {

PronySeries::PronySeries(PronyParameters parameters) : p_(std::move(parameters)) {
  double sum = 0.0;
  for (int i = 0; i < size(); ++i) {
    prony_spec::g.check(p_.terms[i].g, i);
    prony_spec::beta.check(p_.terms[i].beta_per_ms * 1.0e3, i);
    sum += p_.terms[i].g;
  }
  // Rounding of published weights (e.g. 0.043 + ... + 0.000 + 0.127) is tolerated to 1e-12.
  if (sum > 1.0 + 1.0e-12) {
    throw InvalidParameter(std::string(prony_spec::g.key), "sum G_i <= 1 (G_inf >= 0)",
                           fmt::format("sum G_i = {}", format_number(sum)));
  }
  g_inf_ = std::max(0.0, 1.0 - sum);
}

double PronySeries::relaxation(double t_ms) const {
  double g = g_inf_;
  for (const PronyTerm& t : p_.terms) {
    g += t.g * std::exp(-t.beta_per_ms * t_ms);
  }
  return g;
}

PronyFactors PronySeries::factors(int i, double dt_ms) const {
  const PronyTerm& t = p_.terms[static_cast<std::size_t>(i)];
  const double x = t.beta_per_ms * dt_ms;
  // (1 - e^-x) / x, with its series below x = 1e-8 where the quotient loses digits.
  const double ramp = x > 1.0e-8 ? -std::expm1(-x) / x : 1.0 - 0.5 * x;
  return {std::exp(-x), t.g * ramp};
}

std::vector<PronyFactors> PronySeries::all_factors(double dt_ms) const {
  std::vector<PronyFactors> f(p_.terms.size());
  for (int i = 0; i < size(); ++i) {
    f[static_cast<std::size_t>(i)] = factors(i, dt_ms);
  }
  return f;
}

} // namespace dermadyn::material
