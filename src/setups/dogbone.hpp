#pragma once
/// @file dogbone.hpp
/// The dogbone tension test of the source's ch. 3 and its appendix A mesh study.

#include "setups/setup.hpp"

namespace dermadyn::setups {

[[nodiscard]] Setup dogbone_setup();

} // namespace dermadyn::setups
