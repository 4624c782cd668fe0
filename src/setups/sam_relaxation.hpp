#pragma once
/// @file sam_relaxation.hpp
/// Ramp-hold indentation of a skin-adipose-muscle block confined in a rigid tube (ch. 7).

#include "setups/setup.hpp"

namespace dermadyn::setups {

[[nodiscard]] Setup sam_relaxation_setup();

} // namespace dermadyn::setups
