#pragma once
/// @file element_states.hpp
/// Where each element's material state lives, and the element loop's work: one-point
/// elements whose law has a packed kernel (material/law_lanes.hpp) go in batches of
/// tensor::kLanes of one block, their states interleaved as the packed law reads them
/// (material::lane_state_index); a selectively reduced element whose law has one keeps its
/// eight points interleaved; every other element keeps its own state (its points one after
/// the other). Two copies, the states at the start of the step and the ones the step writes,
/// swapped each cycle.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace dermadyn::solver {

class ElementStates {
public:
  /// How an element's state is stored.
  enum class Storage : std::uint8_t {
    own,         ///< its own doubles (its points one after the other)
    batch_lane,  ///< lane lane(e) of its packed batch's interleaved group
    point_lanes, ///< point p is lane p of the element's own interleaved group
  };
  /// What the layout needs of an element.
  struct Element {
    std::size_t state_size; ///< doubles per point (material::state_layout)
    int points;             ///< 1 (one-point) or 8 (selectively reduced)
    int block;
    bool has_lanes; ///< its law has a packed kernel
  };
  /// One item of the element loop: a packed batch from `first`, or the single element `first`.
  struct WorkItem {
    std::size_t first;
    bool packed;
  };

  ElementStates() = default;
  /// Lays out `elements` (solver order); `packed` false: every element by itself (the
  /// reference path, Controls::packed_elements).
  ElementStates(std::span<const Element> elements, bool packed);

  [[nodiscard]] Storage storage(std::size_t e) const { return storage_[e]; }
  /// Where element e's state (or its group's) starts in either copy.
  [[nodiscard]] std::size_t offset(std::size_t e) const { return offset_[e]; }
  /// Where point `point` (-1: the one point) of an own-storage element's state of `size`
  /// doubles per point starts.
  [[nodiscard]] std::size_t own_offset(std::size_t e, int point, std::size_t size) const;
  /// Point `point` (-1: the one point) of element e's state in `states` (a copy), out and in.
  void get(const std::vector<double>& states, std::size_t e, int point,
           std::span<double> out) const;
  void set(std::vector<double>& states, std::size_t e, int point, std::span<const double> in) const;

  /// The states at the start of the step, and those the step writes.
  [[nodiscard]] std::vector<double>& old_states() { return old_; }
  [[nodiscard]] const std::vector<double>& old_states() const { return old_; }
  [[nodiscard]] std::vector<double>& new_states() { return new_; }
  [[nodiscard]] const std::vector<double>& new_states() const { return new_; }
  /// After the initial states are set in old_states(): the step's copy starts equal.
  void start() { new_ = old_; }
  /// The step's states become the next step's start.
  void swap() { old_.swap(new_); }
  /// Work item i's states carried unchanged into the step's copy: an item the step does not
  /// update (time-step subcycling), whose state the swap must still find.
  void keep(std::size_t item);

  [[nodiscard]] const std::vector<WorkItem>& work() const { return work_; }
  /// The first work item of `thread` of `threads` (threads: work().size()): contiguous runs of
  /// about equal estimated cost (bench_solver: an element by itself costs about two packed
  /// element updates, a selective element about eight).
  [[nodiscard]] std::size_t work_begin(int thread, int threads) const;
  /// Work item i's estimated cost (work_begin's units).
  [[nodiscard]] long work_cost(std::size_t item) const {
    return work_cost_start_[item + 1] - work_cost_start_[item];
  }

private:
  std::vector<std::size_t> offset_;
  std::vector<Storage> storage_;
  std::vector<std::uint8_t> lane_; ///< the batch lane of a batch_lane element
  std::vector<double> old_;
  std::vector<double> new_;
  std::vector<WorkItem> work_;
  std::vector<long> work_cost_start_; ///< cumulative cost, one more entry than work_
  /// Where each work item's states start in either copy, one more entry than work_ (an item's
  /// states are one run: its elements' states follow one another).
  std::vector<std::size_t> work_state_start_;
};

} // namespace dermadyn::solver
