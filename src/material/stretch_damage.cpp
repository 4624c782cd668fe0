#include "material/stretch_damage.hpp"

#include <algorithm>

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
}

} // namespace dermadyn::material
