#pragma once
/// @file element_states.hpp
/// Where each element's material state lives, and the element loop's work: one-point
/// elements whose law has a packed kernel (material/law_lanes.hpp) go in batches of
/// tensor::kLanes of one block, their states interleaved as the packed law reads them
/// (material::lane_state_index); a selectively reduced element whose law has one keeps its
/// eight points interleaved; every other element keeps its own state (its points one after
/// the other). Two copies: each element's states at the start of its step are in one, the
/// ones the step writes go to the other, and which is which flips with each update of the
/// element's work item (advance), so an item that a cycle does not update (time-step
/// subcycling) costs nothing.

#include "tensor/cache_aligned.hpp"

#include <array>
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
  /// Element e's state group (its batch's, for a batch_lane element) at the start of its step,
  /// and in the copy that step writes.
  [[nodiscard]] const double* start_of(std::size_t e) const {
    return copies_[current_[e]].data() + offset_[e];
  }
  [[nodiscard]] double* step_of(std::size_t e) {
    return copies_[current_[e] ^ 1U].data() + offset_[e];
  }
  [[nodiscard]] const double* step_of(std::size_t e) const {
    return copies_[current_[e] ^ 1U].data() + offset_[e];
  }
  /// Where point `point` (-1: the one point) of an own-storage element's state of `size`
  /// doubles per point starts in its group.
  [[nodiscard]] static std::size_t own_point_offset(int point, std::size_t size) {
    return static_cast<std::size_t>(point < 0 ? 0 : point) * size;
  }
  /// Point `point` (-1: the one point) of element e's state in its group at `group` (start_of
  /// or step_of), out and in.
  void get(const double* group, std::size_t e, int point, std::span<double> out) const;
  void set(double* group, std::size_t e, int point, std::span<const double> in) const;
  /// Point `point`'s initial state, in both copies.
  void initialise(std::size_t e, int point, std::span<const double> in);
  /// Work item i's step states become the start of its next step (after its update; an item
  /// not updated keeps its start).
  void advance(std::size_t item);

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
  /// The lane of element e's point `point` in its interleaved group: the point for a
  /// point_lanes element, the element's batch lane for a batch_lane one.
  [[nodiscard]] std::size_t lane_of(std::size_t e, int point) const {
    return storage_[e] == Storage::point_lanes ? static_cast<std::size_t>(point) : lane_[e];
  }

  std::vector<std::size_t> offset_;
  std::vector<Storage> storage_;
  std::vector<std::uint8_t> lane_; ///< the batch lane of a batch_lane element
  /// The two copies; an interleaved group (a batch's, a selective element's points) starts a
  /// cache line.
  std::array<std::vector<double, tensor::CacheAligned<double>>, 2> copies_;
  std::vector<std::uint8_t> current_; ///< each element's copy at the start of its step
  std::vector<WorkItem> work_;
  std::vector<long> work_cost_start_; ///< cumulative cost, one more entry than work_
};

} // namespace dermadyn::solver
