#pragma once
/// @file explicit_solver.hpp
/// Explicit central-difference solver (Belytschko, Liu & Moran 2000, box 6.1) with lumped mass,
/// one-point hex8 with Flanagan-Belytschko hourglass control, linear + quadratic bulk viscosity,
/// a stable step from each element's length and its material's wave speed every cycle, erosion,
/// and an energy balance. Element forces are gathered to nodes in a fixed order (node-to-element
/// incidence), so results do not depend on how the element loop is split.

#include "solver/boundary_conditions.hpp"
#include "solver/contact.hpp"
#include "solver/element_set.hpp"
#include "solver/hex8.hpp"
#include "solver/model.hpp"
#include "solver/rigid_bodies.hpp"
#include "solver/subcycling.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace dermadyn::material {
struct LaneResponse;
}

namespace dermadyn::solver {

/// Energies in mJ since the start.
struct Energy {
  double kinetic = 0.0;
  double internal = 0.0; ///< stress work, without hourglass and bulk viscosity
  double hourglass = 0.0;
  double bulk_viscous = 0.0;
  double external_work = 0.0; ///< work of the reactions, gravity and driven rigid bodies,
                              ///< plus the initial kinetic energy
  double eroded = 0.0;        ///< internal energy of eroded elements when they eroded
  double contact = 0.0;       ///< elastic energy stored in the normal penalty springs now
  double friction = 0.0;      ///< work the friction forces took from the relative motion
  /// Largest of the terms' magnitudes (the balance error's denominator), mJ.
  [[nodiscard]] double scale() const;
  /// |kinetic + internal + hourglass + bulk_viscous + eroded + contact + friction -
  /// external_work| / scale(). Kinetic includes the free rigid bodies'.
  [[nodiscard]] double balance_error() const;
};

/// One row of the history.
struct HistoryRow {
  double time_ms;
  double time_step_ms;
  long cycle;
  Energy energy;
  /// Sum of the reaction forces (N) on each boundary condition's node set, in the order
  /// fixed, velocity, displacement.
  std::vector<tensor::Vec3> reaction_N;
  int eroded_elements;
  double max_damage;
  /// Per rigid body: displacement, velocity and the force the nodes exert on it (N).
  struct Body {
    tensor::Vec3 displacement_mm;
    tensor::Vec3 velocity_mm_per_ms;
    tensor::Vec3 contact_force_N;
  };
  std::vector<Body> bodies;
  /// Per contact pair, the force the nodes exert on the body (N), as LS-DYNA's RCFORC.
  std::vector<tensor::Vec3> contact_force_N;
  std::vector<int> contact_nodes; ///< nodes in contact, per pair
};

/// How a run ended.
struct RunEnd {
  enum class Reason {
    end_time,
    first_erosion,
    body_stopped,
    body_left,
    interrupted,
    failed
  } reason;
  std::string message; ///< for `failed`: element, time and a hint
};

class ExplicitSolver {
public:
  /// Validates the mesh and the boundary conditions' node sets (std::invalid_argument).
  explicit ExplicitSolver(Model model);

  /// Runs to the end time (or the first erosion); `on_history` receives a row at t = 0, every
  /// history interval, and at the end. A `stop` found set at the end of a cycle ends the run
  /// there (Reason::interrupted), with a last row.
  RunEnd run(const std::function<void(const HistoryRow&)>& on_history,
             const std::atomic<bool>* stop = nullptr);

  [[nodiscard]] const Model& model() const { return model_; }
  [[nodiscard]] const std::vector<tensor::Vec3>& displacement_mm() const { return u_; }
  [[nodiscard]] const std::vector<tensor::Vec3>& velocity_mm_per_ms() const { return v_; }
  [[nodiscard]] const std::vector<tensor::Mat3>& cauchy_MPa() const {
    return elements_.cauchy_MPa();
  }
  /// Per element block, in block order: the stress work and the hourglass energy of its
  /// elements so far (mJ), summed in element order (LS-DYNA's MATSUM per part).
  using BlockEnergy = solver::BlockEnergy;
  [[nodiscard]] std::vector<BlockEnergy> block_energies() const {
    return elements_.block_energies();
  }
  /// Per element block, in block order: the step its elements allow, time_step_safety times
  /// their smallest stable step (BlockStep), in the first cycle and in the last one so far.
  /// The run's step is the smallest of them, or the contact springs' limit where lower.
  [[nodiscard]] const std::vector<BlockStep>& first_block_steps() const {
    return first_block_steps_;
  }
  [[nodiscard]] std::vector<BlockStep> block_steps() const;
  [[nodiscard]] const std::vector<double>& damage() const { return elements_.damage(); }
  [[nodiscard]] const std::vector<double>& max_stretch() const { return elements_.max_stretch(); }
  /// The material normal N of each element (reference frame) for the laws that have one;
  /// empty when no law of the model has one (Model::material_normals).
  [[nodiscard]] const std::vector<tensor::Vec3>& material_normals() const {
    return elements_.material_normals();
  }
  /// The largest principal stretch at which each element erodes (material::erosion_stretch
  /// at the cube root of its reference volume); infinity where its law does not erode.
  [[nodiscard]] const std::vector<double>& erosion_stretch() const {
    return elements_.erosion_stretch();
  }
  /// The first element that eroded (the lowest index of the first cycle with an erosion), or
  /// -1.
  [[nodiscard]] long first_eroded_element() const { return elements_.first_eroded_element(); }
  /// Element e's reference volume, mm^3 (its characteristic size is the cube root).
  [[nodiscard]] double reference_volume_mm3(std::size_t e) const {
    return elements_.reference_volume_mm3(e);
  }
  /// 1 for an eroded element (2 inside a cycle, until its energy is booked).
  [[nodiscard]] const std::vector<std::uint8_t>& eroded() const { return elements_.eroded(); }
  [[nodiscard]] const std::vector<double>& nodal_mass_g() const { return mass_; }
  /// Displacement of each rigid body (Model::bodies order), mm.
  [[nodiscard]] const std::vector<tensor::Vec3>& body_displacement_mm() const {
    return bodies_.displacements_mm();
  }
  [[nodiscard]] double time_ms() const { return t_; }
  [[nodiscard]] long cycles() const { return cycle_; }
  /// Element updates (elements times force evaluations) done by a packed kernel so far: the
  /// batches of one-point skin elements and the selective skin elements' eight points.
  [[nodiscard]] long packed_element_cycles() const { return elements_.packed_element_cycles(); }
  /// Element updates so far, the start's included: elements times cycles without subcycling,
  /// fewer with it (Controls::subcycle_max).
  [[nodiscard]] long element_updates() const { return elements_.element_updates(); }
  /// Subcycled element updates whose interval outgrew the element's stable step
  /// (ElementSet::oversteps): 0 when the multiples' margin held.
  [[nodiscard]] long subcycling_oversteps() const { return elements_.oversteps(); }
  /// The material state of element e's point `point` (0-7 in a selective element, 0 in a
  /// one-point one) at the current time, in the law's layout (material::state_layout),
  /// wherever the solver keeps it.
  [[nodiscard]] std::vector<double> point_state(std::size_t e, int point) const {
    return elements_.point_state(e, point);
  }

private:
  /// Positions, zero displacements, the initial velocities, zeroed masses, forces, reactions.
  void start_nodes();
  /// The elements' forces at the current positions and half-step velocities after a step of
  /// step_ms, those of the subcycling phase (ElementSet::forces; their states swapped, the
  /// nodal forces gathered): the smallest stable step of those updated, or 0 with failure_ set.
  double element_forces(double step_ms, double slot_ms, int phase);

  // run's steps (the central-difference box, Belytschko et al. 2014, box 6.1).
  /// What the steps carry from one cycle to the next.
  struct Stepping {
    double dt_half = 0.0;     ///< the next step, dt(n+1/2)
    double dt_previous = 0.0; ///< the step before it
    double step_cap = 0.0;    ///< the contact springs' limit (RigidBodies::set_stiffness)
    double next_history = 0.0;
    bool emitted = true;                ///< a history row was written at the current time
    std::vector<tensor::Vec3> v_before; ///< v(n-1/2) during the step
    /// Subcycling: the interval's length in slots of slot_step (1: none), the slot the cycle
    /// is in, the time left in it, whether the cycle starts at the slot's start, and the
    /// eroded elements at the interval's start.
    int interval = 1;
    int slot = 0;
    double slot_step = 0.0;
    double slot_left = 0.0;
    bool boundary = true;
    long eroded_at_start = 0;
    long oversteps = 0;      ///< ElementSet::oversteps at the interval's start
    int plain_intervals = 0; ///< intervals left without subcycling after an overstep
    /// The cycle starts an interval: every node updates, and the energies balance.
    [[nodiscard]] bool interval_start() const { return slot == 0 && boundary; }
  };
  /// 0: forces, contact, reactions and energies at t = 0, the first step; false on a failure.
  bool start_run(Stepping& s);
  /// 0a: a subcycling interval's multiples and length, at its start (subcycling.hpp).
  void start_interval(Stepping& s);
  /// Whether the interval starting now runs without subcycling: the run's last steps, and the
  /// cooldown after an overstep (which it counts down).
  bool plain_interval(Stepping& s) const;
  /// 1: the half-step velocities of the nodes and bodies, the boundary conditions; with
  /// subcycling, of the nodes the phase updates, each with its own step.
  void advance_velocities(double dt_n, Stepping& s);
  /// 2: the reactions and the energies of the step.
  void book_energies(double dt_n, const std::vector<tensor::Vec3>& v_before);
  /// Node n's reaction R = m a + f_int - f_contact on its held dofs, a from its half-step
  /// velocities around a step of dt_n.
  void book_reaction(std::size_t n, double dt_n, const tensor::Vec3& v_before);
  /// 2, with subcycling: each node's and element's work over its own step, the kinetic energy
  /// at the interval's start, where every node has updated (the rows' energies then).
  void book_subcycled_energies(double dt_n, const Stepping& s);
  /// 3: positions at t(n+1).
  void advance_positions(double dt_half);
  /// 4: element and contact forces at t(n+1), the next stable step (within a subcycling
  /// interval: the next cycle's, landing on its slot's end); false on a failure.
  bool next_forces(Stepping& s);
  /// 5: the history row when due, and the run's end when one is met (with a row).
  std::optional<RunEnd> after_cycle(Stepping& s, long eroded_before,
                                    const std::function<void(const HistoryRow&)>& on_history,
                                    const std::atomic<bool>* stop);
  /// Controls::end_at_body met after this cycle (nullopt: go on).
  [[nodiscard]] std::optional<RunEnd::Reason> body_end() const;
  [[nodiscard]] HistoryRow history_row() const;

  Model model_;
  ElementSet elements_; ///< the elements, their states, forces and the element loop
  std::vector<tensor::Vec3> x_;
  std::vector<tensor::Vec3> u_;
  std::vector<tensor::Vec3> v_;
  std::vector<double> mass_;
  std::vector<tensor::Vec3> force_; ///< internal nodal forces (stress + hourglass + bulk)
  BoundaryConditions conditions_;
  std::vector<tensor::Vec3> reaction_;
  RigidBodies bodies_;        ///< the rigid bodies and their contact pairs
  Energy energy_;             ///< all but `internal`, which history_row() derives
  double element_work_ = 0.0; ///< work of all element forces (stress, hourglass, bulk)
  Subcycling subcycling_;
  std::vector<double> node_dt_;            ///< with subcycling: each node's step at its last update
  std::vector<std::uint8_t> near_contact_; ///< with subcycling: RigidBodies::mark_near's
  /// With subcycling: energy_ and element_work_ at the last interval's start, the history
  /// rows' (every node's energy at one time).
  struct Booked {
    Energy energy;
    double element_work;
  };
  std::optional<Booked> at_interval_start_;
  double t_ = 0.0;
  long cycle_ = 0;
  double dt_ = 0.0;
  std::optional<std::string> failure_;
  std::vector<BlockStep> first_block_steps_;
};

} // namespace dermadyn::solver
