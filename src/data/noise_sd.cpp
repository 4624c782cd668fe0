#include "data/noise_sd.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace dermadyn::data {

double noise_sd(const std::vector<double>& v) {
  double sd = 0.0;
  for (const std::size_t lag : {std::size_t{1}, std::size_t{16}}) {
    if (v.size() < 2 * lag + 1) {
      continue;
    }
    std::vector<double> d2(v.size() - 2 * lag);
    for (std::size_t i = 0; i < d2.size(); ++i) {
      d2[i] = std::abs(v[i + 2 * lag] - 2.0 * v[i + lag] + v[i]);
    }
    const auto mid = d2.begin() + static_cast<std::ptrdiff_t>(d2.size() / 2);
    std::nth_element(d2.begin(), mid, d2.end());
    sd = std::max(sd, 1.4826 * *mid / std::sqrt(6.0));
  }
  return sd;
}

} // namespace dermadyn::data
