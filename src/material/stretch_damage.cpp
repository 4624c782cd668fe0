#include "material/stretch_damage.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace dermadyn::material {

StretchDamage::StretchDamage(StretchDamageParameters parameters) : p_(parameters) {
  damage_spec::d1.check(p_.d1);
  damage_spec::d2.check(p_.d2);
  damage_spec::initiation.check(p_.initiation_stretch);
  damage_spec::failure.check(p_.failure_stretch);
  if (!(p_.failure_stretch > p_.initiation_stretch)) {
    throw InvalidParameter(std::string(damage_spec::failure.key),
                           "a failure stretch above the initiation stretch " +
                               format_number(p_.initiation_stretch),
                           format_number(p_.failure_stretch));
  }
  const SizeRegularisation& r = p_.size_regularisation;
  if (r.element_size_mm.size() != r.factor.size()) {
    throw InvalidParameter(
        std::string(damage_spec::factor.key),
        fmt::format("one factor per element size ({})", r.element_size_mm.size()),
        fmt::format("{} factors", r.factor.size()));
  }
  for (std::size_t i = 0; i < r.factor.size(); ++i) {
    damage_spec::size.check(r.element_size_mm[i]);
    damage_spec::factor.check(r.factor[i]);
    if (i > 0 && !(r.element_size_mm[i] > r.element_size_mm[i - 1])) {
      throw InvalidParameter(std::string(damage_spec::size.key), "sizes that increase",
                             format_number(r.element_size_mm[i]) + " after " +
                                 format_number(r.element_size_mm[i - 1]));
    }
    const double stretch = 1.0 + (p_.failure_stretch - 1.0) * r.factor[i];
    if (!(stretch > p_.initiation_stretch) || !(stretch < 10.0)) {
      throw InvalidParameter(std::string(damage_spec::factor.key),
                             "a failure stretch 1 + (lam_f - 1) f between the initiation stretch " +
                                 format_number(p_.initiation_stretch) + " and 10",
                             format_number(stretch) + " for f = " + format_number(r.factor[i]));
    }
  }
}

double StretchDamage::failure_stretch(double element_size_mm) const {
  const SizeRegularisation& r = p_.size_regularisation;
  if (r.factor.empty()) {
    return p_.failure_stretch;
  }
  const std::vector<double>& h = r.element_size_mm;
  double f = r.factor.back();
  if (element_size_mm <= h.front()) {
    f = r.factor.front();
  } else if (element_size_mm < h.back()) {
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(h.begin(), h.end(), element_size_mm) - h.begin());
    const double s = (element_size_mm - h[i - 1]) / (h[i] - h[i - 1]);
    f = r.factor[i - 1] + s * (r.factor[i] - r.factor[i - 1]);
  }
  return 1.0 + (p_.failure_stretch - 1.0) * f;
}

} // namespace dermadyn::material
