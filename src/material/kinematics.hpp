#pragma once
/// @file kinematics.hpp
/// Principal kinematics of a deformation gradient, F = R U with U = sum lambda_k N_k N_k^T.

#include "tensor/tensor.hpp"

namespace dermadyn::material {

/// Principal stretches and frames of F. The laws work in the unrotated (material) frame
/// R^T sigma R, which makes them objective and makes uniaxial tension along a fixed axis
/// reproduce the one-dimensional recurrences exactly.
struct PrincipalKinematics {
  tensor::Vec3 log_stretch; ///< ln lambda_k, ascending
  tensor::Mat3 directions;  ///< N_k as columns (Lagrangian principal directions)
  tensor::Mat3 rotation;    ///< R of the polar decomposition F = R U
  double log_J;             ///< ln det F (the sum of the log stretches)
  double J;                 ///< det F
  double max_stretch;       ///< largest principal stretch
};

/// Throws std::domain_error when det F <= 0 or F is not finite.
[[nodiscard]] PrincipalKinematics principal_kinematics(const tensor::Mat3& F);

} // namespace dermadyn::material
