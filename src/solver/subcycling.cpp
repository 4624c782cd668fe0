#include "solver/subcycling.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::solver {

Subcycling::Subcycling(const Model& model) : max_multiple_(model.controls.subcycle_max) {
  if (max_multiple_ != 1 && max_multiple_ != 2 && max_multiple_ != 4) {
    throw std::invalid_argument(fmt::format("subcycle_max: expected 1 (off), 2 or 4, found {}",
                                            model.controls.subcycle_max));
  }
  const mesh::Mesh& m = model.mesh;
  const auto nodes = static_cast<std::size_t>(m.node_count());
  small_.assign(nodes, 0);
  multiple_.assign(nodes, 1);
  last_.assign(nodes, 0.0);
  const auto mark = [&](const std::string& set) {
    for (const int n : m.node_set(set).nodes) {
      small_[static_cast<std::size_t>(n)] = 1;
    }
  };
  for (const VelocityBc& bc : model.velocities) {
    mark(bc.node_set);
  }
  for (const DisplacementBc& bc : model.displacements) {
    mark(bc.node_set);
  }
}

int Subcycling::start_interval(ElementSet& elements, double h_ms, double limit, bool plain,
                               double previous_step_ms, std::vector<std::uint8_t>& near,
                               double strike_speed) {
  previous_length_ = length_;
  if (plain) {
    std::fill(multiple_.begin(), multiple_.end(), std::uint8_t{1});
  } else {
    elements.node_multiples(h_ms, limit, max_multiple_, strike_speed, multiple_);
    for (std::size_t n = 0; n < multiple_.size(); ++n) {
      multiple_[n] = small_[n] != 0 || near[n] != 0 ? std::uint8_t{1} : multiple_[n];
      near[n] = 0;
    }
  }
  elements.set_multiples(multiple_);
  length_ = multiple_.empty() ? 1 : *std::max_element(multiple_.begin(), multiple_.end());
  if (previous_length_ == 1) { // every node's last interval was the last cycle's step
    std::fill(last_.begin(), last_.end(), previous_step_ms);
  }
  return length_;
}

} // namespace dermadyn::solver
