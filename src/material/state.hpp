#pragma once
/// @file state.hpp
/// Self-describing internal state of a law: each variable has a name, a number of components,
/// an initial value and whether it is worth writing out. Term counts are runtime sizes.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace dermadyn::material {

/// One internal variable of a law.
struct StateVariable {
  std::string name;
  int components;
  double initial;
  bool output;
  std::vector<double> initial_components = {}; ///< per component, when they differ (else empty)
};

/// The ordered internal variables of a law; a point's state is one contiguous array of
/// `size()` doubles in this order.
class StateLayout {
public:
  /// Appends a variable; returns its offset in the state array.
  std::size_t add(std::string name, int components, double initial, bool output);
  /// Appends a variable whose components start at different values (e.g. a direction).
  std::size_t add(std::string name, std::vector<double> initial, bool output);
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] const std::vector<StateVariable>& variables() const { return variables_; }
  /// Offset of a variable by name; throws std::out_of_range for an unknown name.
  [[nodiscard]] std::size_t offset(const std::string& name) const;
  /// Fills `state` (of size()) with the initial values.
  void initialise(std::span<double> state) const;
  /// A freshly initialised state array.
  [[nodiscard]] std::vector<double> initial_state() const;

private:
  std::vector<StateVariable> variables_;
  std::vector<std::size_t> offsets_;
  std::size_t size_ = 0;
};

} // namespace dermadyn::material
