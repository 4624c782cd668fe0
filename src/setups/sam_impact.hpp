#pragma once
/// @file sam_impact.hpp
/// Rigid impactor on a skin-adipose-muscle body region (the source's ch. 7 and 8).

#include "setups/setup.hpp"

namespace dermadyn::setups {

[[nodiscard]] Setup sam_impact_setup();

} // namespace dermadyn::setups
