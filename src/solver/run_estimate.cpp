#include "solver/run_estimate.hpp"

#include "mesh/size_limit.hpp"
#include "solver/explicit_solver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dermadyn::solver {

double RunEstimate::seconds_per_cycle(int threads) const {
  const double one_point = elements - selective_elements;
  const double single =
      one_point / kOnePointElementCyclesPerS + selective_elements / kSelectiveElementCyclesPerS;
  return single / (1.0 + kExtraThreadGain * std::max(0, threads - 1));
}

RunEstimate estimate_run(const Model& model) {
  RunEstimate e;
  const Controls& c = model.controls;
  // Block b's elements are numbered from first[b] on, in block order (the solver's order).
  std::vector<std::size_t> first;
  std::size_t count = 0;
  for (const mesh::ElementBlock& b : model.mesh.blocks) {
    first.push_back(count);
    count += b.elements.size();
    if (c.selective(b.name)) {
      e.selective_elements += double(b.elements.size());
    }
  }
  for (const std::size_t element : c.one_point_elements) {
    const auto block = std::upper_bound(first.begin(), first.end(), element) - first.begin() - 1;
    if (block >= 0 && element < count &&
        c.selective(model.mesh.blocks[static_cast<std::size_t>(block)].name)) {
      e.selective_elements -= 1.0;
    }
  }
  e.elements = double(count);
  e.nodes = double(model.mesh.node_count());
  e.memory_bytes = mesh::kBaseBytes +
                   (e.elements - e.selective_elements) * mesh::kOnePointElementBytes +
                   e.selective_elements * mesh::kSelectiveElementBytes;
  return e;
}

double first_step_ms(const Model& model) {
  return first_step(model).step_ms;
}

FirstStep first_step(const Model& model) {
  Model one = model;
  one.controls.end_cycle = 1;
  ExplicitSolver solver(std::move(one));
  FirstStep out;
  (void)solver.run([&](const HistoryRow& row) {
    if (row.cycle == 0) {
      out.step_ms = row.time_step_ms;
    }
  });
  out.blocks = solver.first_block_steps();
  return out;
}

std::string FirstStep::setter() const {
  return blocks.empty() ? std::string() : smallest_step_first(blocks).front().block;
}

void check_memory(const RunEstimate& estimate, std::string_view what) {
  mesh::check_bytes(what, estimate.elements, estimate.memory_bytes, false);
}

std::string readable_duration(double seconds) {
  if (seconds < 10.0) {
    return fmt::format("{:.2g} s", seconds);
  }
  if (seconds < 90.0) {
    return fmt::format("{:.0f} s", seconds);
  }
  if (seconds < 5400.0) {
    return fmt::format("{:.0f} min", seconds / 60.0);
  }
  return fmt::format("{:.1f} h", seconds / 3600.0);
}

} // namespace dermadyn::solver
