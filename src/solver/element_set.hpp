#pragma once
/// @file element_set.hpp
/// The model's elements and everything the solver keeps per element: their reference
/// geometry (FB gradients, the selective elements' Gauss points), material states
/// (element_states.hpp), forces, stresses, damage, energies and erosion, and the element loop
/// that updates them each cycle: one-point hex8 with FB hourglass control or the selectively
/// reduced 2x2x2 element (F-bar), packed batches of tensor::kLanes elements through the lane
/// kernels (element_set_lanes.cpp), the rest element by element (element_set.cpp).

#include "material/law_lanes.hpp"
#include "solver/element_states.hpp"
#include "solver/hex8.hpp"
#include "solver/lane_batch.hpp"
#include "solver/model.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace dermadyn::solver {

/// Per element block: the stress work and the hourglass energy of its elements so far (mJ),
/// summed in element order (LS-DYNA's MATSUM per part).
struct BlockEnergy {
  std::string block;
  double stress_work_mJ;
  double hourglass_mJ;
};

/// Per element block: the smallest stable step of its elements in the last cycle, ms
/// (infinity where every element has eroded): which block sets the step, and how much further
/// the others could step (LS-DYNA's d3hsp lists the smallest steps). ElementSet's are before
/// the time-step safety factor, ExplicitSolver's after it.
struct BlockStep {
  std::string block;
  double stable_ms;
};
/// The blocks, the one that sets the step first (ties: in block order).
[[nodiscard]] std::vector<BlockStep> smallest_step_first(std::vector<BlockStep> steps);

class ElementSet {
public:
  ElementSet() = default;
  /// The elements of `model`'s blocks in block order (std::invalid_argument for a material
  /// or one-point index out of range, an inverted Gauss point, a missing layer normal); adds
  /// each element's lumped mass (an eighth per node) to `nodal_mass_g`.
  ElementSet(const Model& model, std::vector<double>& nodal_mass_g);

  [[nodiscard]] std::size_t size() const { return elements_.size(); }
  /// The element forces at positions x and half-step velocities v (x0: the reference
  /// positions) at t_ms, after a step of step_ms (0 at the start); the energy of the
  /// elements that erode is added to `eroded_mJ` in element order. Returns the smallest
  /// stable step of the elements updated, or 0 with failure() set (the lowest failing
  /// element, with a hint).
  /// Subcycling: `phase` is the slot of the interval that the cycle ends, 1 to its length (0:
  /// every element; 1 also for a cycle that ends within a slot). A work item updates when its
  /// multiple (set_multiples) divides the phase: after step_ms at multiple 1, else after its
  /// multiple of the slot's step slot_ms. The others keep their forces and states. Without
  /// subcycling every multiple is 1 and every element updates every cycle.
  double forces(const std::vector<tensor::Vec3>& x, const std::vector<tensor::Vec3>& v,
                const std::vector<tensor::Vec3>& x0, double t_ms, double step_ms, double slot_ms,
                int phase, double& eroded_mJ);
  [[nodiscard]] const std::optional<std::string>& failure() const { return failure_; }
  /// The material states of the elements the last forces() updated become their next
  /// step's start.
  void advance_states();
  /// The nodal internal forces: each node's element forces summed in element order.
  void gather(std::vector<tensor::Vec3>& force) const;
  /// The step's hourglass and bulk viscosity powers (W), summed in element order; books each
  /// element's hourglass energy over dt_n.
  [[nodiscard]] std::array<double, 2> step_powers(double dt_n);
  /// step_powers with subcycling: the hourglass and bulk viscosity energies (mJ) of the
  /// elements updated in the last forces(), each over its own central step, half its last
  /// interval plus half its next one (step_ms at multiple 1, else its multiple of the slot's
  /// slot_ms), summed in element order.
  [[nodiscard]] std::array<double, 2> subcycled_step_energies(double step_ms, double slot_ms);
  /// Updates of items with a subcycled node (multiple 2 or more) whose stable step fell below
  /// that node's interval, so far: 0 when the multiples' margin held (a run's diagnosis).
  [[nodiscard]] long oversteps() const { return oversteps_; }

  // Time-step subcycling (ExplicitSolver; Smolinski, Belytschko & Neal 1988's nodal
  // partition).
  /// Each node's multiple of the step h: the largest power of two up to max_multiple that
  /// every element of the node allows, m h <= limit times the element's stable step in its
  /// last update (1 for a node of no live element). With strike_speed > 0 (an
  /// impactor closing in at that speed, mm/ms), the step it would have if struck: its bulk
  /// viscosity at L |div v| = strike_speed, s / (q + sqrt(q^2 + 1)) with q = linear +
  /// quadratic strike_speed / c and c its reference step length over s.
  void node_multiples(double h_ms, double limit, int max_multiple, double strike_speed,
                      std::vector<std::uint8_t>& out) const;
  /// Each work item then steps at the smallest multiple of its elements' nodes, so that every
  /// element of a node is updated whenever the node is. All 1: no subcycling.
  void set_multiples(const std::vector<std::uint8_t>& node_multiple);
  /// Marks every node of each element that has a marked node (one element ring more).
  void spread_to_elements(std::vector<std::uint8_t>& marked) const;

  [[nodiscard]] const std::vector<tensor::Mat3>& cauchy_MPa() const { return stress_; }
  [[nodiscard]] std::vector<BlockEnergy> block_energies() const;
  [[nodiscard]] std::vector<BlockStep> block_steps() const;
  [[nodiscard]] const std::vector<double>& damage() const { return damage_; }
  [[nodiscard]] const std::vector<double>& max_stretch() const { return max_stretch_; }
  [[nodiscard]] const std::vector<tensor::Vec3>& material_normals() const { return normals_; }
  [[nodiscard]] const std::vector<double>& erosion_stretch() const { return erosion_stretch_; }
  [[nodiscard]] long first_eroded_element() const { return first_eroded_; }
  [[nodiscard]] double reference_volume_mm3(std::size_t e) const {
    return reference_[e].volume_mm3;
  }
  /// 1 for an eroded element (2 inside a cycle, until its energy is booked).
  [[nodiscard]] const std::vector<std::uint8_t>& eroded() const { return eroded_; }
  [[nodiscard]] long eroded_count() const;
  [[nodiscard]] long packed_element_cycles() const { return packed_element_cycles_; }
  /// Element updates (each element's forces computed, eroded ones counted) so far.
  [[nodiscard]] long element_updates() const { return element_updates_; }
  /// The material state of element e's point `point` now (ExplicitSolver::point_state).
  [[nodiscard]] std::vector<double> point_state(std::size_t e, int point) const;

private:
  // The constructor's steps, in order.
  /// elements_ from the blocks (material indices and one-point element indices checked).
  void list_elements(const Model& model);
  /// The per-element arrays of forces, energies, stresses and damage.
  void start_elements();
  /// Reference gradients, densities, erosion stretches, lumped masses, the selective
  /// elements' Gauss points and the layer normals.
  void reference_geometry(const Model& model, std::vector<double>& mass);
  /// Element e's eight Gauss points (std::invalid_argument for one inverted).
  void add_quadrature(std::size_t e, const Nodes8& x, const std::string& block);
  /// The states' layout, the given normals and every point's initial state.
  void start_states(const Model& model);
  /// The node-to-element incidence, the fixed order of the force gather.
  void build_incidence(const Model& model);

  struct ElementRef {
    int block;
    int material;
    mesh::Hex8 nodes;
    int quadrature = -1; ///< index into quadrature_ for a selectively reduced element
  };
  /// The law's response of one element and the stress part of its nodal forces.
  struct StressForces {
    std::array<tensor::Vec3, 8> force;
    tensor::Mat3 cauchy_MPa; ///< volume mean
    double damage;           ///< largest of the element's points
    double max_stretch;
    bool failed; ///< at any point
    double wave_speed_mm_per_ms;
    double hourglass_wave_speed_mm_per_ms;
    bool packed = false; ///< the law ran packed (the selective element's eight points)
  };
  /// A run of up to tensor::kLanes selective elements (selective_run) prepared in lanes
  /// ahead of their element_force: the mean gradients, eight elements at a time, and for each
  /// element whose states are Storage::point_lanes its points' F-bar, F^-T and the law's
  /// kinematics of F-bar, tensor::kLaneGroups elements' eigen-decompositions at a time (the
  /// same bits as one element at a time).
  struct SelectiveLanes {
    std::size_t first = 0;
    std::size_t count = 0;
    std::array<Hex8Gradient, tensor::kLanes> gradients;
    /// Element first + i's entry in inverse_transpose and kinematics; -1: none, the element
    /// needs the point law (an inverted point or a kinematics the packed law does not cover)
    /// or its states are not point_lanes.
    std::array<int, tensor::kLanes> slot;
    std::array<tensor::LaneMatrix, tensor::kLanes> inverse_transpose;
    std::array<material::LaneKinematics, tensor::kLanes> kinematics;
    [[nodiscard]] bool holds(std::size_t e) const { return e >= first && e < first + count; }
    /// Element e's mean gradient at nodes x: the run's if it holds e, else hex8_gradient(x).
    [[nodiscard]] static Hex8Gradient gradient(const SelectiveLanes* run, std::size_t e,
                                               const Nodes8& x) {
      return run != nullptr && run->holds(e) ? run->gradients[e - run->first] : hex8_gradient(x);
    }
  };
  /// A run of up to tensor::kLaneGroups packed batches (consecutive packed work items,
  /// packed_run) gathered ahead of their forces: each batch's nodes, gradients and F, and the
  /// law's kinematics of the batches' F, their eigen-decompositions interleaved (the same bits
  /// as one batch at a time).
  struct PackedLanes {
    std::size_t first_item = 0;
    std::size_t count = 0;
    std::array<BatchNodes, tensor::kLaneGroups> nodes;
    std::array<BatchKinematics, tensor::kLaneGroups> gradients;
    std::array<material::LaneKinematics, tensor::kLaneGroups> kinematics;
    /// false: a lane of the batch is eroded or inverted, or its kinematics are out of the
    /// packed law's range; its elements go to element_force.
    std::array<bool, tensor::kLaneGroups> ready;
    [[nodiscard]] bool holds(std::size_t item) const {
      return item >= first_item && item < first_item + count;
    }
  };
  /// The loop over the work items (forces()).
  double element_forces(double step_ms, double slot_ms, int phase);
  /// The subcycling level of the items a phase updates: those of multiple up to 2^level.
  [[nodiscard]] int level_due(int phase) const;
  /// The first work item of `thread` of `threads` among the items a level updates: contiguous
  /// runs of about equal cost of those items (ElementStates::work_begin without subcycling).
  [[nodiscard]] std::size_t work_begin(int thread, int threads, int level) const;
  [[nodiscard]] bool item_due(std::size_t item, int level) const {
    return item_level_[item] <= level;
  }
  /// The law of element e at F, with the state of `point` (-1: the one-point element's single
  /// state); an error message for a failed update or a non-finite stress.
  std::optional<std::string> law_update(std::size_t e, int point, const tensor::Mat3& F,
                                        material::Response& r);
  /// One-point: the law at the mean F, forces sigma b_a.
  std::optional<std::string> one_point_stress(std::size_t e, const Nodes8& x, const Hex8Gradient& g,
                                              StressForces& out);
  /// Selectively reduced: the law at F-bar in each of the eight points; forces from each
  /// point's deviatoric stress and the mean pressure.
  /// `run`: the prepared run holding e (nullptr or another: selective_alone).
  std::optional<std::string> selective_stress(std::size_t e, const Nodes8& x, const Hex8Gradient& g,
                                              const SelectiveLanes* run, StressForces& out);
  /// One element's forces; sets `stable` to its stable step and adds 1 to `packed` if its law
  /// ran packed; returns an error message for an inverted element, a failed material update or
  /// a non-finite stress. `run`: the prepared run that holds a selective element (nullptr for
  /// a one-point one).
  std::optional<std::string> element_force(std::size_t e, double material_dt_ms, double& stable,
                                           long& packed, const SelectiveLanes* run = nullptr);
  /// hex8_gradient of the `count` (1 to tensor::kLanes) elements from `first` at the current
  /// nodes, lane by lane (hex8_gradient_lanes: the same bits), into out[0, count).
  void gradients_in_lanes(std::size_t first, std::size_t count,
                          std::array<Hex8Gradient, tensor::kLanes>& out) const;
  /// selective_stress of an element outside a prepared run: a run of its own.
  std::optional<std::string> selective_alone(std::size_t e, const Nodes8& x, const Hex8Gradient& g,
                                             StressForces& out);
  /// The run of `count` selective elements from `first`, prepared (SelectiveLanes).
  void prepare_selective(std::size_t first, std::size_t count, SelectiveLanes& run) const;
  /// How many work items from `i` (below `end`) are single selective elements numbered on from
  /// item i's that the level updates, up to tensor::kLanes: those whose gradients run as one
  /// lane group.
  [[nodiscard]] std::size_t selective_run(std::size_t i, std::size_t end, int level) const;
  /// selective_stress with the eight points as lanes (F, F-bar and the kinematics from the
  /// prepared run, the packed law, the forces), for an element whose states are
  /// Storage::point_lanes; false, having changed nothing but
  /// the element's new states, where a point needs the point law (an inverted point, a law out
  /// of the packed kernel's range, a non-finite stress): selective_stress then runs point by
  /// point and reports the error.
  bool packed_selective(std::size_t e, const Hex8Gradient& g, const SelectiveLanes& run,
                        StressForces& out);
  /// element_force of the tensor::kLanes elements from `first` (a packed batch: one-point
  /// skin elements of one block, states adjacent), packed, from its entry `slot` of the
  /// prepared run; lowers `stable` to their steps.
  /// Returns false, having changed nothing but the batch's new states, when a lane needs
  /// element_force (an inverted element, a law out of the packed kernel's range, a non-finite
  /// stress): the caller then runs element_force on each element of the batch.
  bool packed_forces(std::size_t first, const PackedLanes& run, std::size_t slot,
                     double material_dt_ms, double& stable);
  /// How many work items from `i` (below `end`) are packed batches that the level updates, up
  /// to tensor::kLaneGroups.
  [[nodiscard]] std::size_t packed_run(std::size_t i, std::size_t end, int level) const;
  /// The run of `count` packed work items from item `i`, gathered (PackedLanes).
  void prepare_packed(std::size_t i, std::size_t count, PackedLanes& run) const;
  /// packed_forces' stages that read the arrays: the cache lines of the batch at `next`
  /// asked for, and the batch's nodes gathered into lanes.
  void prefetch_batch(std::size_t next, std::size_t material) const;
  void gather_batch(std::size_t first, BatchNodes& n) const;
  /// The packed law (material::update_lanes) of element e's material from the kinematics k, on
  /// lanes whose states follow one another from states_.offset(e); false: a lane needs the
  /// point law.
  bool packed_lanes(std::size_t e, const material::LaneKinematics& k, material::LaneResponse& r);

  std::vector<material::Material> materials_;
  Controls controls_;
  std::vector<std::string> block_names_;
  std::vector<ElementRef> elements_;
  ElementStates states_; ///< the material states and the element loop's work split
  std::vector<Hex8Gradient> reference_;
  /// Each element's reference step length V0 / sqrt(2 sum |b0_a|^2) (node_multiples).
  std::vector<double> reference_length_;
  std::vector<Hex8Quadrature> quadrature_;
  /// quadrature_ with the eight points as lanes: dN/dX as [node][direction][point] and the
  /// points' reference volumes, in one block for packed_selective.
  struct LaneQuadrature {
    std::array<std::array<tensor::Lanes, 3>, 8> dN_dX;
    tensor::Lanes volume_mm3;
  };
  std::vector<LaneQuadrature> quadrature_lanes_;
  std::vector<double> density_;
  /// Per subcycling level and material (level * materials + material), this cycle.
  std::vector<material::StepFactors> step_factors_;
  /// The subcycling: each work item's level (log2 of its multiple of the step), each
  /// element's, the largest, and per level the cumulative cost of the items it updates (one
  /// more entry than the items; empty without subcycling).
  std::vector<std::uint8_t> item_level_;
  /// The largest multiple of an item's nodes: an update of an item of span 2 or more whose
  /// stable step is below span x the slot's step is an overstep (oversteps()).
  std::vector<std::uint8_t> item_span_;
  [[nodiscard]] bool overstepped(std::size_t item, double slot_ms, double stable) const {
    return item_span_[item] > 1 && static_cast<double>(item_span_[item]) * slot_ms > stable;
  }
  /// The step of an update at `level`: the cycle's step_ms at level 0, else 2^level times the
  /// slot's step slot_ms.
  [[nodiscard]] static double level_step(int level, double step_ms, double slot_ms) {
    return level == 0 ? step_ms : static_cast<double>(1 << level) * slot_ms;
  }
  std::vector<std::uint8_t> element_level_;
  int max_level_ = 0;
  int last_due_ = 0; ///< the level the last forces() updated (level_due)
  std::vector<std::vector<long>> due_cost_start_;
  /// Each element's interval up to its last update (its law's step then), ms; -1 once that
  /// update's energies are booked (subcycled_step_energies).
  std::vector<double> element_elapsed_;
  std::vector<std::array<tensor::Vec3, 8>> element_force_;
  std::vector<double> element_hourglass_power_;
  std::vector<double> element_hourglass_energy_;
  std::vector<double> element_bulk_power_;
  std::vector<double> element_energy_;
  std::vector<double> element_step_; ///< each element's stable step in the last cycle, ms
  std::vector<std::array<double, 12>> hourglass_stress_;
  std::vector<int> incidence_start_;
  std::vector<std::pair<int, int>> incidence_; ///< (element, local node), by node
  std::vector<tensor::Mat3> stress_;
  std::vector<double> damage_;
  std::vector<double> max_stretch_;
  std::vector<tensor::Vec3> normals_;
  std::vector<std::uint8_t> eroded_;
  std::vector<double> erosion_stretch_;
  long first_eroded_ = -1;
  long packed_element_cycles_ = 0;
  long element_updates_ = 0;
  long oversteps_ = 0;
  std::optional<std::string> failure_;
  /// What forces() was given, for the loop's functions.
  const std::vector<tensor::Vec3>* x_ = nullptr;
  const std::vector<tensor::Vec3>* v_ = nullptr;
  const std::vector<tensor::Vec3>* x0_ = nullptr;
  double t_ = 0.0;
  double* eroded_mJ_ = nullptr;
};

} // namespace dermadyn::solver
