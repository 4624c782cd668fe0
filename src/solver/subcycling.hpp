#pragma once
/// @file subcycling.hpp
/// The nodes' side of time-step subcycling by nodal partition (Smolinski, Belytschko & Neal
/// 1988, IJNME 26:349; LS-DYNA's *CONTROL_SUBCYCLE).
///
/// - An interval is a few slots of the step h. Each node updates its velocity every m-th slot
///   (m a power of two), with the central difference of its own steps; positions advance every
///   cycle.
/// - A node's multiple is the largest that all its elements allow (ElementSet::node_multiples).
/// - Nodes of a prescribed velocity or displacement, and the contact nodes that may touch a body
///   within twice the interval (RigidBodies::mark_near), take 1: the penalty springs are sized
///   for h.
/// - Every element of a node is updated whenever the node is (ElementSet::set_multiples), so no
///   force is ever held.
/// - The nodes and elements of multiple 1 take shorter cycles within a slot when their stable
///   step falls (an impact's first contact), landing on the slot's end.
///
/// docs/notes/subcycling-plan.md gives the design and its checks.

#include "solver/element_set.hpp"
#include "solver/model.hpp"

#include <cstdint>
#include <vector>

namespace dermadyn::solver {

class Subcycling {
public:
  Subcycling() = default;
  /// `model`'s nodes, with the largest multiple Controls::subcycle_max (1: off;
  /// std::invalid_argument for one that is not 1, 2 or 4).
  explicit Subcycling(const Model& model);
  /// The largest multiple, Controls::subcycle_max.
  [[nodiscard]] int max_multiple() const { return max_multiple_; }

  [[nodiscard]] bool enabled() const { return max_multiple_ > 1; }
  /// A new interval after the elements' update at its start, with step h_ms: each node's
  /// multiple from its elements' stable steps (m h <= limit x the step), or 1 for every node
  /// when `plain` (the run's last steps); 1 too for the nodes `near` marks (contact nodes that
  /// may touch a body; it is cleared for the next interval). The elements' multiples follow.
  /// `previous_step_ms`: the step of the cycle before (0 at the run's start). Returns the
  /// interval's length in cycles: the largest multiple.
  /// `strike_speed`: ElementSet::node_multiples'.
  int start_interval(ElementSet& elements, double h_ms, double limit, bool plain,
                     double previous_step_ms, std::vector<std::uint8_t>& near, double strike_speed);
  /// Every node steps h in this interval and the last: the solver's plain central difference
  /// (the same arithmetic as without subcycling).
  [[nodiscard]] bool uniform() const { return length_ == 1 && previous_length_ == 1; }
  /// Whether node n updates its velocity at a cycle that starts in slot `slot` of the interval
  /// (0 to its length - 1; a slot is one step h), at the slot's start (`boundary`) or within
  /// it: the nodes of multiple 1 every cycle, the others at the start of every m-th slot.
  [[nodiscard]] bool due(std::size_t n, int slot, bool boundary) const {
    return multiple_[n] == 1 || (boundary && slot % multiple_[n] == 0);
  }
  /// Node n's central step at its update now: half its last interval plus half its next (the
  /// cycle's step step_ms for multiple 1, else its multiple of the slot's h_ms), which becomes
  /// its last.
  double node_step(std::size_t n, double step_ms, double h_ms) {
    const double next = multiple_[n] == 1 ? step_ms : static_cast<double>(multiple_[n]) * h_ms;
    const double dt = 0.5 * (last_[n] + next);
    last_[n] = next;
    return dt;
  }
  [[nodiscard]] const std::vector<std::uint8_t>& multiples() const { return multiple_; }

private:
  int max_multiple_ = 1;
  std::vector<std::uint8_t> small_; ///< 1: the node always steps h (prescribed motion)
  std::vector<std::uint8_t> multiple_;
  std::vector<double> last_; ///< each node's last interval, ms
  int length_ = 1;
  int previous_length_ = 1;
};

} // namespace dermadyn::solver
