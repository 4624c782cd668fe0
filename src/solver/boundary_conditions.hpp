#pragma once
/// @file boundary_conditions.hpp
/// The model's nodal boundary conditions: which degrees of freedom are held (fixed supports,
/// symmetry planes, and those a prescribed velocity or displacement drives), the prescribed
/// motions of each step, and the reaction sums per condition for the history.

#include "solver/model.hpp"

#include <array>
#include <vector>

namespace dermadyn::solver {

class BoundaryConditions {
public:
  BoundaryConditions() = default;
  /// Reads the fixed, velocity and displacement conditions of `model` (std::out_of_range for a
  /// node set the mesh lacks, std::invalid_argument for a dof outside 0-2).
  explicit BoundaryConditions(const Model& model);

  /// Whether node n's direction d is held (by a fixed condition or a driven one).
  [[nodiscard]] bool held(std::size_t n, int d) const {
    return held_[n][static_cast<std::size_t>(d)];
  }
  /// Sets the held components of node n's velocity to zero.
  void hold(std::size_t n, tensor::Vec3& v) const {
    for (int d = 0; d < 3; ++d) {
      if (held(n, d)) {
        v(d) = 0.0;
      }
    }
  }
  /// The prescribed half-step velocities of a step of dt_half from t_ms: a velocity condition's
  /// curve at the mid step, a displacement condition's the velocity that lands on its curve at
  /// the step's end.
  void drive(double t_ms, double dt_half, const std::vector<tensor::Vec3>& u_mm,
             std::vector<tensor::Vec3>& v_mm_per_ms) const;
  /// The sum of `reaction` over each condition's nodes, in the order fixed, velocity,
  /// displacement (HistoryRow::reaction_N).
  [[nodiscard]] std::vector<tensor::Vec3>
  reaction_sums(const std::vector<tensor::Vec3>& reaction) const;

private:
  std::vector<std::array<bool, 3>> held_;
  std::vector<std::vector<int>> sets_; ///< each condition's nodes, in reaction order
  std::vector<VelocityBc> velocities_;
  std::vector<std::vector<int>> velocity_nodes_;
  std::vector<DisplacementBc> displacements_;
  std::vector<std::vector<int>> displacement_nodes_;
};

} // namespace dermadyn::solver
