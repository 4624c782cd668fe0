#pragma once
/// @file lane_batch.hpp
/// The lane arrays of a packed batch of tensor::kLanes one-point elements as
/// ElementSet::packed_forces passes them from stage to stage (element_set_lanes.cpp).

#include "solver/hex8.hpp"
#include "tensor/lanes.hpp"

#include <array>

namespace dermadyn::solver {

/// The nodes' current (x) and reference (X) coordinates and velocities (v), lane by lane.
struct BatchNodes {
  LaneNodes x;
  LaneNodes v;
  LaneNodes X;
};

/// Reference and current gradients b_a and volumes, and the deformation gradient.
struct BatchKinematics {
  LaneNodes b0;
  tensor::Lanes volume0;
  LaneNodes b;
  tensor::Lanes volume;
  tensor::LaneMatrix F;
};

/// The nodal forces and what the stages compute on the way: the stress power, div v,
/// sum |b_a|^2, the bulk viscosity's power, the hourglass coefficient, the stable step and the
/// hourglass power.
struct BatchForces {
  std::array<std::array<tensor::Lanes, 3>, 8> force;
  tensor::Lanes stress_power;
  tensor::Lanes divergence;
  tensor::Lanes bb;
  tensor::Lanes bulk_power;
  tensor::Lanes coefficient;
  tensor::Lanes step;
  tensor::Lanes hourglass_power;
};

} // namespace dermadyn::solver
