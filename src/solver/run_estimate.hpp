#pragma once
/// @file run_estimate.hpp
/// What a run will cost, from its model before the solver allocates anything: memory from the
/// measured bytes per element (mesh/size_limit.hpp), time per cycle from the measured element
/// throughputs of docs/performance.md. Estimates to tell a user what is coming (issue 29), not
/// figures to report.

#include "solver/element_set.hpp"
#include "solver/model.hpp"

#include <cmath>
#include <string>
#include <string_view>

namespace dermadyn::solver {

/// Element-cycles per second on one thread, measured on sam-impact (19,344 elements, skin law
/// with damage, 2026-12-18): one-point 3.08 M, selectively reduced 0.67 M.
inline constexpr double kOnePointElementCyclesPerS = 3.0e6;
inline constexpr double kSelectiveElementCyclesPerS = 0.65e6;
/// Each thread past the first adds about half a thread's throughput (1.37-1.51x on 2 threads
/// in the same runs; docs/performance.md).
inline constexpr double kExtraThreadGain = 0.5;

struct RunEstimate {
  double elements = 0.0;
  double selective_elements = 0.0; ///< after the far field's one-point elements
  double nodes = 0.0;
  double memory_bytes = 0.0;
  /// Wall time of one cycle on `threads` threads, s.
  [[nodiscard]] double seconds_per_cycle(int threads) const;
  /// Cycles to `end_ms` at a constant step `step_ms` (the first step: an estimate).
  [[nodiscard]] static double cycles(double end_ms, double step_ms) {
    return std::ceil(end_ms / step_ms);
  }
};

[[nodiscard]] RunEstimate estimate_run(const Model& model);

/// The stable step of the model's first cycle, ms: the solver's own, from one cycle run on a
/// copy of the model (after check_memory: it allocates the solver's state).
[[nodiscard]] double first_step_ms(const Model& model);

/// The same cycle's step and the step each block allows (ExplicitSolver::first_block_steps),
/// and the block whose elements set it (empty without elements).
struct FirstStep {
  double step_ms = NAN;
  std::vector<BlockStep> blocks;
  [[nodiscard]] std::string setter() const;
};
[[nodiscard]] FirstStep first_step(const Model& model);

/// Throws mesh::TooLarge when the model's solver state needs more than the memory limit
/// (mesh::memory_limit_bytes); `what` names the model in the message.
void check_memory(const RunEstimate& estimate, std::string_view what);

/// "1.2 h", "3 min", "40 s": a duration as a user reads it.
[[nodiscard]] std::string readable_duration(double seconds);

} // namespace dermadyn::solver
