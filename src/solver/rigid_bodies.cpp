#include "solver/rigid_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::solver {

using tensor::Vec3;

namespace {

void check_body(const RigidBody& b) {
  validate(b.shape, b.name);
  if (!(b.mass_g >= 0.0)) {
    throw std::invalid_argument(
        fmt::format("rigid body {}: expected a mass >= 0 g, found {}", b.name, b.mass_g));
  }
  for (int d = 0; d < 3; ++d) {
    if (b.fixed_dofs[static_cast<std::size_t>(d)] && b.initial_velocity_mm_per_ms(d) != 0.0) {
      throw std::invalid_argument(fmt::format(
          "rigid body {}: expected no initial velocity along fixed direction {}, found {} mm/ms",
          b.name, d, b.initial_velocity_mm_per_ms(d)));
    }
  }
  if (b.mass_g == 0.0 && b.motions.empty() && b.initial_velocity_mm_per_ms != Vec3::Zero()) {
    throw std::invalid_argument(fmt::format(
        "rigid body {}: expected no initial velocity for a held body (mass 0, no motion), "
        "found ({}, {}, {}) mm/ms",
        b.name, b.initial_velocity_mm_per_ms(0), b.initial_velocity_mm_per_ms(1),
        b.initial_velocity_mm_per_ms(2)));
  }
  for (const RigidBody::Motion& motion : b.motions) {
    if (motion.dof < 0 || motion.dof > 2 ||
        b.fixed_dofs[static_cast<std::size_t>(std::clamp(motion.dof, 0, 2))]) {
      throw std::invalid_argument(
          fmt::format("rigid body {}: expected a motion along a free dof 0, 1 or 2, found {}",
                      b.name, motion.dof));
    }
  }
}

} // namespace

RigidBodies::RigidBodies(const Model& model)
    : bodies_(model.bodies), contacts_(model.contacts),
      node_force_(static_cast<std::size_t>(model.mesh.node_count()), Vec3::Zero()) {
  for (const RigidBody& b : bodies_) {
    check_body(b);
    u_.push_back(Vec3::Zero());
    v_.push_back(b.initial_velocity_mm_per_ms);
    free_.push_back(b.mass_g > 0.0 && b.motions.empty());
  }
  if (const Controls::BodyEnd& end = model.controls.end_at_body;
      end.when != Controls::BodyEnd::When::never) {
    if (end.body < 0 || end.body >= static_cast<int>(bodies_.size()) ||
        bodies_[static_cast<std::size_t>(end.body)].initial_velocity_mm_per_ms == Vec3::Zero()) {
      throw std::invalid_argument(
          fmt::format("end at body {}: expected a body index in [0, {}) with an initial velocity",
                      end.body, bodies_.size()));
    }
  }
  for (const Contact& c : contacts_) {
    if (c.body < 0 || c.body >= static_cast<int>(bodies_.size())) {
      throw std::invalid_argument(fmt::format("contact on {}: body index {} out of range [0, {})",
                                              c.node_set, c.body, bodies_.size()));
    }
    pairs_.emplace_back(c, bodies_[static_cast<std::size_t>(c.body)], model.mesh);
  }
  results_.resize(pairs_.size());
}

Vec3 RigidBodies::force_N(std::size_t b) const {
  Vec3 f = Vec3::Zero();
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    if (static_cast<std::size_t>(pairs_[p].body()) == b) {
      f -= results_[p].force_on_nodes_N;
    }
  }
  return f;
}

bool RigidBodies::touching(std::size_t b) const {
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    if (static_cast<std::size_t>(pairs_[p].body()) == b && results_[p].nodes_in_contact > 0) {
      return true;
    }
  }
  return false;
}

double RigidBodies::set_stiffness(const std::vector<double>& nodal_mass_g, double dt0_ms,
                                  double safety) {
  double cap = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto b = static_cast<std::size_t>(pairs_[p].body());
    pairs_[p].set_stiffness(nodal_mass_g, free_[b] ? bodies_[b].mass_g : 0.0, dt0_ms);
    const double s = contacts_[p].penalty_scale;
    const double f = std::min(safety, 0.99);
    cap = std::min(cap, dt0_ms * std::sqrt(4.0 * (1.0 - f * f) / s));
  }
  return cap;
}

void RigidBodies::contact_forces(const std::vector<Vec3>& x_mm, const std::vector<Vec3>& v,
                                 double dt_ms) {
  if (pairs_.empty()) {
    return; // node_force_ stays zero
  }
  for (Vec3& f : node_force_) {
    f = Vec3::Zero();
  }
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto b = static_cast<std::size_t>(pairs_[p].body());
    results_[p] = pairs_[p].add_forces(x_mm, v, dt_ms, u_[b], v_[b], node_force_);
  }
}

double RigidBodies::mark_near(const std::vector<Vec3>& x_mm, const std::vector<Vec3>& v_mm_per_ms,
                              double horizon_ms, std::vector<std::uint8_t>& near) const {
  double closing = 0.0;
  for (const ContactPair& pair : pairs_) {
    const auto b = static_cast<std::size_t>(pair.body());
    closing = std::max(closing, pair.mark_near(x_mm, v_mm_per_ms, u_[b], v_[b], horizon_ms, near));
  }
  return closing;
}

void RigidBodies::advance(double t_ms, double dt_n, double dt_half, const Vec3& gravity) {
  v_before_ = v_; // keeps its capacity: no allocation per cycle
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const RigidBody& body = bodies_[b];
    if (free_[b]) {
      v_[b] += dt_n * (force_N(b) / body.mass_g + gravity);
    }
    for (int d = 0; d < 3; ++d) {
      if (body.fixed_dofs[static_cast<std::size_t>(d)]) {
        v_[b](d) = 0.0;
      }
    }
    for (const RigidBody::Motion& motion : body.motions) {
      v_[b](motion.dof) = motion.kind == RigidBody::Motion::Kind::velocity
                              ? motion.curve.at(t_ms + 0.5 * dt_half)
                              : (motion.curve.at(t_ms + dt_half) - u_[b](motion.dof)) / dt_half;
    }
  }
}

void RigidBodies::move(double dt_half) {
  for (std::size_t b = 0; b < u_.size(); ++b) {
    u_[b] += dt_half * v_[b];
  }
}

double RigidBodies::spring_energy_mJ() const {
  double energy = 0.0;
  for (const PairResult& p : results_) {
    energy += p.spring_energy_mJ;
  }
  return energy;
}

void RigidBodies::add_kinetic_energy(double& kinetic_mJ) const {
  for (std::size_t b = 0; b < v_.size(); ++b) {
    if (free_[b]) {
      kinetic_mJ += 0.5 * bodies_[b].mass_g * v_[b].squaredNorm();
    }
  }
}

void RigidBodies::add_step_energy(const Vec3& gravity, double& kinetic_mJ,
                                  double& external_power_W) const {
  for (std::size_t b = 0; b < v_.size(); ++b) {
    const Vec3 v_mean = 0.5 * (v_before_[b] + v_[b]);
    const Vec3 force = force_N(b);
    if (free_[b]) {
      const double mass = bodies_[b].mass_g;
      kinetic_mJ += 0.5 * mass * v_mean.squaredNorm();
      external_power_W += mass * gravity.dot(v_mean);
    } else {
      external_power_W -= force.dot(v_mean); // the driver holds the body against the nodes
    }
  }
}

double RigidBodies::friction_power_W(const std::vector<Vec3>& v_before,
                                     const std::vector<Vec3>& v_after) const {
  double power = 0.0;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto b = static_cast<std::size_t>(pairs_[p].body());
    power += pairs_[p].friction_power(v_before, v_after, 0.5 * (v_before_[b] + v_[b]));
  }
  return power;
}

} // namespace dermadyn::solver
