#pragma once
/// @file model.hpp
/// What the explicit solver runs: a mesh, its materials, boundary conditions and controls.

#include "material/material.hpp"
#include "mesh/mesh.hpp"

#include <string>
#include <utility>
#include <vector>

namespace dermadyn::solver {

/// Piecewise-linear table value(time_ms); constant beyond its ends.
class Curve {
public:
  Curve() = default;
  /// Throws std::invalid_argument for no points or times that do not increase.
  explicit Curve(std::vector<std::pair<double, double>> points);
  [[nodiscard]] double at(double time_ms) const;

private:
  std::vector<std::pair<double, double>> points_;
};

enum class HourglassForm { viscous, stiffness };

/// Degrees of freedom held at zero velocity (fixed supports, symmetry planes).
struct FixedBc {
  std::string node_set;
  std::array<bool, 3> dofs;
};

/// A prescribed velocity (mm/ms) on one degree of freedom of a node set.
struct VelocityBc {
  std::string node_set;
  int dof;
  Curve velocity_mm_per_ms;
};

struct Controls {
  double end_time_ms = 1.0;
  double time_step_safety = 0.9;
  double hourglass_coefficient = 0.1;
  HourglassForm hourglass_form = HourglassForm::viscous;
  double bulk_viscosity_linear = 0.06;
  double bulk_viscosity_quadratic = 1.5;
  /// A stable step below this stops the run (time-step collapse), ms.
  double min_time_step_ms = 1.0e-9;
  double history_interval_ms = 0.01;
  bool end_at_first_erosion = false;
  /// Stop after this many cycles (0: no limit), as LS-DYNA's ENDCYC.
  long end_cycle = 0;
};

/// A prescribed displacement (mm) on one degree of freedom of a node set: the velocity of each
/// step is chosen so that the displacement lands on the curve at the end of the step.
struct DisplacementBc {
  std::string node_set;
  int dof;
  Curve displacement_mm;
};

/// Velocity of a node set at t = 0.
struct InitialVelocity {
  std::string node_set;
  tensor::Vec3 velocity_mm_per_ms;
};

/// A rigid, fixed, frictionless plane that the nodes of a set may not cross: penalty contact
/// with a mass-scaled stiffness k = 0.1 m / dt0^2 per node (dt0 the first stable step; LS-DYNA's
/// soft-constraint scale factor 0.1), a
/// linear spring and so conservative. Nodes on the side the normal points to are free.
struct RigidPlane {
  std::string node_set;
  tensor::Vec3 point_mm;
  tensor::Vec3 normal; ///< unit normal, pointing to the allowed side
};

struct Model {
  mesh::Mesh mesh;
  std::vector<material::Material> materials;
  std::vector<FixedBc> fixed;
  std::vector<VelocityBc> velocities;
  std::vector<DisplacementBc> displacements;
  std::vector<InitialVelocity> initial_velocities;
  std::vector<RigidPlane> planes;
  Controls controls;
};

} // namespace dermadyn::solver
