#pragma once
/// @file rigid_bodies.hpp
/// The model's rigid bodies (translating: the set-ups' impactors and plates sit on symmetry
/// axes) and the penalty contact of node sets on them: their displacements and half-step
/// velocities, the pairs' forces on the nodes, and each body's share of the energy balance.

#include "solver/contact.hpp"
#include "solver/model.hpp"

#include <vector>

namespace dermadyn::solver {

class RigidBodies {
public:
  RigidBodies() = default;
  /// Validates the bodies (shape, mass, initial velocity against fixed directions and held
  /// bodies, motions on free directions), the end-at-body control and the contacts' bodies and
  /// node sets (std::invalid_argument, std::out_of_range).
  explicit RigidBodies(const Model& model);

  [[nodiscard]] std::size_t size() const { return bodies_.size(); }
  /// Whether body b moves under its forces (mass > 0, no prescribed motion).
  [[nodiscard]] bool free(std::size_t b) const { return free_[b]; }
  [[nodiscard]] const tensor::Vec3& displacement_mm(std::size_t b) const { return u_[b]; }
  [[nodiscard]] const tensor::Vec3& velocity_mm_per_ms(std::size_t b) const { return v_[b]; }
  [[nodiscard]] const std::vector<tensor::Vec3>& displacements_mm() const { return u_; }
  /// The force the nodes exert on body b (N), from this cycle's pair results.
  [[nodiscard]] tensor::Vec3 force_N(std::size_t b) const;
  [[nodiscard]] const std::vector<PairResult>& pair_results() const { return results_; }
  /// Whether a pair of body b has a node in contact.
  [[nodiscard]] bool touching(std::size_t b) const;

  /// The pairs' penalty stiffness from the nodal masses and the first stable step dt0 (ms);
  /// returns the step cap the springs need: springs of omega^2 dt0^2 = s on top of the
  /// elements' (omega dt)^2 <= (2 f)^2 stay inside the central-difference limit 4 while
  /// dt <= dt0 sqrt(4 (1 - f^2) / s), f the time-step safety factor (at most 0.99).
  [[nodiscard]] double set_stiffness(const std::vector<double>& nodal_mass_g, double dt0_ms,
                                     double safety);
  /// The pairs' forces at positions x after a step of dt_ms (0 at the start); their sum per
  /// node is contact_force_N() (zero without pairs).
  void contact_forces(const std::vector<tensor::Vec3>& x_mm,
                      const std::vector<tensor::Vec3>& v_mm_per_ms, double dt_ms);
  [[nodiscard]] const std::vector<tensor::Vec3>& contact_force_N() const { return node_force_; }

  /// Half-step velocities over a step from t_ms: free bodies by their force and gravity, held
  /// directions at zero, prescribed ones from their curves (velocity at the mid step,
  /// displacement at its end); the velocities before are kept for the energies.
  void advance(double t_ms, double dt_n, double dt_half, const tensor::Vec3& gravity);
  /// Displacements over the half step.
  void move(double dt_half);

  /// The normal springs' energy now, mJ.
  [[nodiscard]] double spring_energy_mJ() const;
  /// Adds the free bodies' kinetic energy at their current velocities to `kinetic` (mJ), body
  /// by body (the balance's order of sums).
  void add_kinetic_energy(double& kinetic_mJ) const;
  /// Adds, body by body, the last step's (mean of the velocities before and after advance)
  /// kinetic energy of the free bodies to `kinetic` and the power of gravity on them and of
  /// the drivers holding the other bodies against the nodes to `external_power`.
  void add_step_energy(const tensor::Vec3& gravity, double& kinetic_mJ,
                       double& external_power_W) const;
  /// ContactPair::mark_near of every pair, at the bodies' current positions and velocities:
  /// the largest relative speed of a marked node.
  double mark_near(const std::vector<tensor::Vec3>& x_mm,
                   const std::vector<tensor::Vec3>& v_mm_per_ms, double horizon_ms,
                   std::vector<std::uint8_t>& near) const;
  /// Power of the pairs' friction forces over the last step, W.
  [[nodiscard]] double friction_power_W(const std::vector<tensor::Vec3>& v_before,
                                        const std::vector<tensor::Vec3>& v_after) const;

private:
  std::vector<RigidBody> bodies_;
  std::vector<Contact> contacts_;
  std::vector<ContactPair> pairs_;
  std::vector<PairResult> results_;      ///< at the current positions
  std::vector<tensor::Vec3> node_force_; ///< sum over the pairs, per node
  std::vector<tensor::Vec3> u_;
  std::vector<tensor::Vec3> v_;
  std::vector<tensor::Vec3> v_before_; ///< v_ at the start of the cycle
  std::vector<bool> free_;
};

} // namespace dermadyn::solver
