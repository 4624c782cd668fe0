#pragma once
/// @file model.hpp
/// What the explicit solver runs: a mesh, its materials, boundary conditions and controls.

#include "material/material.hpp"
#include "mesh/mesh.hpp"
#include "solver/rigid_surface.hpp"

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
  /// The (time_ms, value) points, times increasing.
  [[nodiscard]] const std::vector<std::pair<double, double>>& points() const { return points_; }

private:
  std::vector<std::pair<double, double>> points_;
};

enum class HourglassForm { viscous, stiffness };

/// One-point hex8 with hourglass control (LS-DYNA ELFORM 1), or the fully integrated 2x2x2
/// element with the volumetric part of F taken from the element's mean (F-bar, de Souza Neto
/// et al. 1996), LS-DYNA's selectively reduced ELFORM 2: no hourglass modes, eight law
/// updates per element.
enum class ElementFormulation { one_point, selective_reduced };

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
  /// The formulation of the blocks named in `formulation_blocks` (empty: every block); the
  /// other blocks are one-point.
  ElementFormulation element_formulation = ElementFormulation::one_point;
  std::vector<std::string> formulation_blocks;
  /// Whether the elements of `block` take the selectively reduced formulation (before
  /// one_point_elements).
  [[nodiscard]] bool selective(const std::string& block) const;
  /// Elements (indices in block order, the solver's numbering) that are one-point whatever
  /// their block's formulation: a far field where the full integration buys nothing (the
  /// graded ring of an impact model, sam-impact's `formulation_region: fine`).
  std::vector<std::size_t> one_point_elements;
  /// One-point skin elements go through the packed kernel in batches of tensor::kLanes (same
  /// equations, stresses equal to rounding); false: element by element, the reference path.
  bool packed_elements = true;
  double bulk_viscosity_linear = 0.06;
  double bulk_viscosity_quadratic = 1.5;
  /// A stable step below this stops the run (time-step collapse), ms.
  double min_time_step_ms = 1.0e-9;
  double history_interval_ms = 0.01;
  bool end_at_first_erosion = false;
  /// Ends the run on a rigid body's motion: `stops` once its velocity along its initial
  /// velocity has come through zero (an impactor at maximum penetration), `leaves` once it
  /// moves back and no node of its contact pairs touches it (the rebound, contact lost).
  struct BodyEnd {
    enum class When { never, stops, leaves };
    int body = -1;
    When when = When::never;
  } end_at_body;
  /// Stop after this many cycles (0: no limit), as LS-DYNA's ENDCYC.
  long end_cycle = 0;
  /// Time-step subcycling (solver/subcycling.hpp, LS-DYNA's *CONTROL_SUBCYCLE): the largest
  /// multiple of the run's step that an element group and its nodes may take, 1 (off), 2 or 4.
  int subcycle_max = 1;
  /// Acceleration of gravity on every node and free rigid body, mm/ms^2 (9.81e-3 = 1 g).
  tensor::Vec3 gravity_mm_per_ms2 = tensor::Vec3::Zero();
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

/// A rigid body that translates (no rotation: the set-ups' impactors and plates sit on
/// symmetry axes). A free body moves under its contact forces and gravity; `fixed_dofs` hold
/// directions at their initial velocity component; a `motion` prescribes one direction's
/// velocity or displacement from a curve (not on a fixed direction). A body with `mass_g` = 0
/// and no motion is held in place (plates, tubes; an initial velocity is refused); a driven
/// body's other directions keep their initial velocity.
struct RigidBody {
  std::string name;
  Shape shape;
  double mass_g = 0.0;
  tensor::Vec3 initial_velocity_mm_per_ms = tensor::Vec3::Zero();
  std::array<bool, 3> fixed_dofs{false, false, false};
  struct Motion {
    enum class Kind { velocity, displacement } kind;
    int dof;
    Curve curve; ///< mm/ms or mm against ms
  };
  std::vector<Motion> motions;
};

/// Penalty contact of every node of `node_set` against rigid body `body` (index into
/// Model::bodies), with Coulomb friction mu = mu_d + (mu_s - mu_d) exp(-decay |v_slip|)
/// (LS-DYNA's FS, FD, DC).
struct Contact {
  std::string node_set;
  int body;
  double static_friction = 0.0;
  double dynamic_friction = 0.0;
  double friction_decay_ms_per_mm = 0.0;
  /// Penalty stiffness k = scale * m_eff / dt0^2 per node (m_eff the node's mass reduced with
  /// the body's, dt0 the first stable step). 0.5 keeps the explicit step stable with the
  /// default safety factor 0.9 (see explicit_solver.cpp).
  double penalty_scale = 0.5;
};

struct Model {
  mesh::Mesh mesh;
  std::vector<material::Material> materials;
  std::vector<FixedBc> fixed;
  std::vector<VelocityBc> velocities;
  std::vector<DisplacementBc> displacements;
  std::vector<InitialVelocity> initial_velocities;
  std::vector<RigidBody> bodies;
  std::vector<Contact> contacts;
  /// The material normal N of each element (block order, then element order) for laws with
  /// one (the transversely isotropic skin); one vector: every element's; empty: each element's
  /// layer normal (solver::layer_normal), the skin surface's normal for every set-up's mesh.
  std::vector<tensor::Vec3> material_normals;
  Controls controls;
};

/// The axes (0, 1, 2) normal to the model's symmetry planes: a fixed boundary condition on the
/// node set `symmetry_x`, `symmetry_y` or `symmetry_z` that holds that axis's degree of
/// freedom (the generators put those sets on the planes x, y, z = 0).
[[nodiscard]] std::vector<int> symmetry_axes(const Model& model);
/// The share of the whole specimen the model holds: 1/2 per symmetry plane (a quarter model:
/// 0.25). Energies, reactions and contact forces are the model's; a set-up's figures are the
/// whole specimen's.
[[nodiscard]] double model_fraction(const Model& model);

} // namespace dermadyn::solver
