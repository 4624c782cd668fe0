#include "solver/contact.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::solver {

using tensor::Vec3;

ContactPair::ContactPair(const Contact& spec, const RigidBody& body, const mesh::Mesh& mesh)
    : spec_(spec), shape_(body.shape), nodes_(mesh.node_set(spec.node_set).nodes) {
  const auto require = [&](bool ok, const char* what, double found) {
    if (!ok) {
      throw std::invalid_argument(fmt::format("contact {} / {}: expected {}, found {}",
                                              spec.node_set, body.name, what, found));
    }
  };
  require(spec.static_friction >= 0.0, "a static friction coefficient >= 0", spec.static_friction);
  require(spec.dynamic_friction >= 0.0 && spec.dynamic_friction <= spec.static_friction,
          "a dynamic friction coefficient in [0, static]", spec.dynamic_friction);
  require(spec.friction_decay_ms_per_mm >= 0.0, "a friction decay >= 0 (ms/mm)",
          spec.friction_decay_ms_per_mm);
  require(spec.penalty_scale > 0.0 && spec.penalty_scale <= 1.0, "a penalty scale in (0, 1]",
          spec.penalty_scale);
  stiffness_.assign(nodes_.size(), 0.0);
  tangential_N_.assign(nodes_.size(), Vec3::Zero());
}

void ContactPair::set_stiffness(const std::vector<double>& nodal_mass_g, double body_mass_g,
                                double dt0_ms) {
  // k = s m_eff / dt0^2 gives the node-body spring omega^2 dt0^2 = s (m_eff = m M / (m + M)).
  double reduced_sum = 0.0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const double m = nodal_mass_g[static_cast<std::size_t>(nodes_[i])];
    const double m_eff = body_mass_g > 0.0 ? m * body_mass_g / (m + body_mass_g) : m;
    stiffness_[i] = spec_.penalty_scale * m_eff / (dt0_ms * dt0_ms);
    reduced_sum += m_eff;
  }
  // The body's own mode with every node touching: omega^2 dt0^2 = s sum(m_eff) / M; kept
  // below 1 (well inside the central-difference limit of 4).
  if (body_mass_g > 0.0) {
    const double body_mode = spec_.penalty_scale * reduced_sum / body_mass_g;
    if (body_mode > 1.0) {
      for (double& k : stiffness_) {
        k /= body_mode;
      }
    }
  }
}

double ContactPair::friction_power(const std::vector<Vec3>& v_before,
                                   const std::vector<Vec3>& v_after,
                                   const Vec3& body_velocity_mm_per_ms) const {
  double power = 0.0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (tangential_N_[i].squaredNorm() > 0.0) {
      const auto n = static_cast<std::size_t>(nodes_[i]);
      power += tangential_N_[i].dot(0.5 * (v_before[n] + v_after[n]) - body_velocity_mm_per_ms);
    }
  }
  return power;
}

double ContactPair::mark_near(const std::vector<Vec3>& x_mm, const std::vector<Vec3>& v_mm_per_ms,
                              const Vec3& body_offset_mm, const Vec3& body_velocity_mm_per_ms,
                              double horizon_ms, std::vector<std::uint8_t>& near) const {
  const double body_speed = body_velocity_mm_per_ms.norm();
  double closing = 0.0;
  for (const int node : nodes_) {
    const auto n = static_cast<std::size_t>(node);
    const double reach = horizon_ms * (body_speed + v_mm_per_ms[n].norm());
    if (distance(shape_, x_mm[n], body_offset_mm).distance_mm <= reach) {
      near[n] = 1;
      closing = std::max(closing, (v_mm_per_ms[n] - body_velocity_mm_per_ms).norm());
    }
  }
  return closing;
}

PairResult ContactPair::add_forces(const std::vector<Vec3>& x_mm,
                                   const std::vector<Vec3>& v_mm_per_ms, double dt_ms,
                                   const Vec3& body_offset_mm, const Vec3& body_velocity_mm_per_ms,
                                   std::vector<Vec3>& node_force_N) {
  PairResult result;
  const bool friction = spec_.static_friction > 0.0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const auto n = static_cast<std::size_t>(nodes_[i]);
    const SurfaceDistance s = distance(shape_, x_mm[n], body_offset_mm);
    if (s.distance_mm >= 0.0) {
      tangential_N_[i] = Vec3::Zero();
      continue;
    }
    const double k = stiffness_[i];
    const double normal_force = -k * s.distance_mm; // > 0, along s.normal
    Vec3 f = normal_force * s.normal;
    result.spring_energy_mJ += 0.5 * k * s.distance_mm * s.distance_mm;
    ++result.nodes_in_contact;
    if (friction) {
      // Elastic predictor on the slip increment, then the return to the Coulomb cone.
      const Vec3 relative = v_mm_per_ms[n] - body_velocity_mm_per_ms;
      const Vec3 slip_rate = relative - relative.dot(s.normal) * s.normal;
      Vec3 old = tangential_N_[i] - tangential_N_[i].dot(s.normal) * s.normal;
      const double old_norm = old.norm();
      if (old_norm > 0.0) {
        old *= tangential_N_[i].norm() / old_norm; // rotated onto the tangent plane
      }
      Vec3 trial = old - k * dt_ms * slip_rate;
      const double mu =
          spec_.dynamic_friction + (spec_.static_friction - spec_.dynamic_friction) *
                                       std::exp(-spec_.friction_decay_ms_per_mm * slip_rate.norm());
      const double limit = mu * normal_force;
      const double trial_norm = trial.norm();
      if (trial_norm > limit) {
        trial *= limit / trial_norm;
      }
      tangential_N_[i] = trial;
      f += trial;
    }
    node_force_N[n] += f;
    result.force_on_nodes_N += f;
  }
  return result;
}

} // namespace dermadyn::solver
