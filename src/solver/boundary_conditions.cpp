#include "solver/boundary_conditions.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::solver {

using tensor::Vec3;

BoundaryConditions::BoundaryConditions(const Model& model)
    : held_(static_cast<std::size_t>(model.mesh.node_count()), {false, false, false}),
      velocities_(model.velocities), displacements_(model.displacements) {
  const mesh::Mesh& m = model.mesh;
  for (const FixedBc& bc : model.fixed) {
    const std::vector<int>& nodes = m.node_set(bc.node_set).nodes;
    for (const int n : nodes) {
      for (std::size_t d = 0; d < 3; ++d) {
        held_[static_cast<std::size_t>(n)][d] |= bc.dofs[d];
      }
    }
    sets_.push_back(nodes);
  }
  const auto drive = [&](const char* kind, const std::string& set, int dof) {
    if (dof < 0 || dof > 2) {
      throw std::invalid_argument(
          fmt::format("{} on {}: expected dof 0, 1 or 2, found {}", kind, set, dof));
    }
    const std::vector<int>& nodes = m.node_set(set).nodes;
    for (const int n : nodes) {
      held_[static_cast<std::size_t>(n)][static_cast<std::size_t>(dof)] = true;
    }
    return nodes;
  };
  for (const DisplacementBc& bc : displacements_) {
    displacement_nodes_.push_back(drive("displacement", bc.node_set, bc.dof));
  }
  for (const VelocityBc& bc : velocities_) {
    velocity_nodes_.push_back(drive("velocity", bc.node_set, bc.dof));
  }
  sets_.insert(sets_.end(), velocity_nodes_.begin(), velocity_nodes_.end());
  sets_.insert(sets_.end(), displacement_nodes_.begin(), displacement_nodes_.end());
}

void BoundaryConditions::drive(double t_ms, double dt_half, const std::vector<Vec3>& u_mm,
                               std::vector<Vec3>& v_mm_per_ms) const {
  for (std::size_t k = 0; k < velocities_.size(); ++k) {
    const VelocityBc& bc = velocities_[k];
    const double value = bc.velocity_mm_per_ms.at(t_ms + 0.5 * dt_half);
    for (const int n : velocity_nodes_[k]) {
      v_mm_per_ms[static_cast<std::size_t>(n)](bc.dof) = value;
    }
  }
  for (std::size_t k = 0; k < displacements_.size(); ++k) {
    const DisplacementBc& bc = displacements_[k];
    const double target = bc.displacement_mm.at(t_ms + dt_half);
    for (const int n : displacement_nodes_[k]) {
      const auto i = static_cast<std::size_t>(n);
      v_mm_per_ms[i](bc.dof) = (target - u_mm[i](bc.dof)) / dt_half;
    }
  }
}

std::vector<Vec3> BoundaryConditions::reaction_sums(const std::vector<Vec3>& reaction) const {
  std::vector<Vec3> sums;
  for (const std::vector<int>& nodes : sets_) {
    Vec3 total = Vec3::Zero();
    for (const int n : nodes) {
      total += reaction[static_cast<std::size_t>(n)];
    }
    sums.push_back(total);
  }
  return sums;
}

} // namespace dermadyn::solver
