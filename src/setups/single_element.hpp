#pragma once
/// @file single_element.hpp
/// The single-element verification of the source's appendix A.

#include "setups/setup.hpp"

namespace dermadyn::setups {

[[nodiscard]] Setup single_element_setup();

} // namespace dermadyn::setups
