#pragma once
/// @file contact.hpp
/// Penalty contact of the nodes of a node set against one rigid body, with Coulomb friction.
/// Normal: f = -k d n for a node at signed distance d < 0 from the body's surface (n its
/// outward normal), a linear spring of energy k d^2 / 2. Tangential: an elastic-slip spring
/// of the same k on the slip increment, capped at mu |f_n| (the return map of LS-DYNA's
/// Coulomb friction, theory manual section 23.8), mu = mu_d + (mu_s - mu_d) exp(-c |v_slip|).
/// Every node of the set is tested every cycle, so nodes exposed by erosion keep contacting.

#include "mesh/mesh.hpp"
#include "solver/model.hpp"

#include <cstdint>
#include <vector>

namespace dermadyn::solver {

/// What one pair did this cycle.
struct PairResult {
  tensor::Vec3 force_on_nodes_N = tensor::Vec3::Zero(); ///< the body feels minus this
  double spring_energy_mJ = 0.0;                        ///< normal springs, k d^2 / 2
  int nodes_in_contact = 0;
};

class ContactPair {
public:
  /// `spec` and the body it names; the node set is looked up in `mesh` (std::out_of_range).
  ContactPair(const Contact& spec, const RigidBody& body, const mesh::Mesh& mesh);

  /// Sets the per-node penalty stiffness from the nodal masses (g), the body's mass (0 for a
  /// held or driven body) and the first stable step dt0 (ms); scales it down where the free
  /// body is light against the nodes it may meet, so its own mode stays stable.
  void set_stiffness(const std::vector<double>& nodal_mass_g, double body_mass_g, double dt0_ms);

  /// Adds the contact forces at positions x (mm) to `node_force_N`, given the half-step
  /// velocities v (mm/ms) over the step dt_ms that led to x, and the body's displacement and
  /// half-step velocity.
  PairResult add_forces(const std::vector<tensor::Vec3>& x_mm,
                        const std::vector<tensor::Vec3>& v_mm_per_ms, double dt_ms,
                        const tensor::Vec3& body_offset_mm,
                        const tensor::Vec3& body_velocity_mm_per_ms,
                        std::vector<tensor::Vec3>& node_force_N);

  /// Power of the friction forces of the last add_forces() on the relative motion,
  /// sum f_t . (v_i - v_body), with node velocities the mean of `v_before` and `v_after` (the
  /// half steps around the forces' time) and the body's mean velocity; W.
  [[nodiscard]] double friction_power(const std::vector<tensor::Vec3>& v_before,
                                      const std::vector<tensor::Vec3>& v_after,
                                      const tensor::Vec3& body_velocity_mm_per_ms) const;

  /// Sets near[n] to 1 for each node of the set that may touch the body within horizon_ms:
  /// its distance from the surface at most horizon_ms times its speed plus the body's (the
  /// nodes that must keep the run's step under subcycling, subcycling.hpp). Returns the
  /// largest speed of such a node relative to the body, mm/ms (0: none).
  double mark_near(const std::vector<tensor::Vec3>& x_mm,
                   const std::vector<tensor::Vec3>& v_mm_per_ms, const tensor::Vec3& body_offset_mm,
                   const tensor::Vec3& body_velocity_mm_per_ms, double horizon_ms,
                   std::vector<std::uint8_t>& near) const;

  [[nodiscard]] const std::vector<int>& nodes() const { return nodes_; }
  [[nodiscard]] int body() const { return spec_.body; }

private:
  Contact spec_;
  Shape shape_;
  std::vector<int> nodes_;
  std::vector<double> stiffness_;          ///< N/mm per node of the set
  std::vector<tensor::Vec3> tangential_N_; ///< friction force per node, carried over steps
};

} // namespace dermadyn::solver
