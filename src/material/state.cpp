#include "material/state.hpp"

#include <algorithm>
#include <stdexcept>

namespace dermadyn::material {

std::size_t StateLayout::add(std::string name, int components, double initial, bool output) {
  const std::size_t at = size_;
  variables_.push_back({std::move(name), components, initial, output});
  offsets_.push_back(at);
  size_ += static_cast<std::size_t>(components);
  return at;
}

std::size_t StateLayout::add(std::string name, std::vector<double> initial, bool output) {
  const int components = static_cast<int>(initial.size());
  const std::size_t at = add(std::move(name), components, 0.0, output);
  variables_.back().initial_components = std::move(initial);
  return at;
}

std::size_t StateLayout::offset(const std::string& name) const {
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    if (variables_[i].name == name) {
      return offsets_[i];
    }
  }
  throw std::out_of_range("no internal variable named '" + name + "'");
}

void StateLayout::initialise(std::span<double> state) const {
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    const auto first = state.begin() + static_cast<std::ptrdiff_t>(offsets_[i]);
    const StateVariable& v = variables_[i];
    if (v.initial_components.empty()) {
      std::fill(first, first + v.components, v.initial);
    } else {
      std::copy(v.initial_components.begin(), v.initial_components.end(), first);
    }
  }
}

std::vector<double> StateLayout::initial_state() const {
  std::vector<double> state(size_);
  initialise(state);
  return state;
}

} // namespace dermadyn::material
