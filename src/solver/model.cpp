#include "solver/model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dermadyn::solver {

bool Controls::selective(const std::string& block) const {
  return element_formulation == ElementFormulation::selective_reduced &&
         (formulation_blocks.empty() ||
          std::find(formulation_blocks.begin(), formulation_blocks.end(), block) !=
              formulation_blocks.end());
}

Curve::Curve(std::vector<std::pair<double, double>> points) : points_(std::move(points)) {
  if (points_.empty()) {
    throw std::invalid_argument("curve: expected at least one (time_ms, value) point, found none");
  }
  for (std::size_t i = 1; i < points_.size(); ++i) {
    if (!(points_[i].first > points_[i - 1].first)) {
      throw std::invalid_argument("curve: expected increasing times, found " +
                                  std::to_string(points_[i - 1].first) + " then " +
                                  std::to_string(points_[i].first));
    }
  }
}

double Curve::at(double time_ms) const {
  if (time_ms <= points_.front().first) {
    return points_.front().second;
  }
  if (time_ms >= points_.back().first) {
    return points_.back().second;
  }
  const auto upper = std::upper_bound(points_.begin(), points_.end(), time_ms,
                                      [](double t, const auto& p) { return t < p.first; });
  const auto lower = upper - 1;
  const double s = (time_ms - lower->first) / (upper->first - lower->first);
  return lower->second + s * (upper->second - lower->second);
}

std::vector<int> symmetry_axes(const Model& model) {
  std::vector<int> axes;
  for (int axis = 0; axis < 3; ++axis) {
    const std::string name = std::string("symmetry_") + "xyz"[axis];
    if (std::any_of(model.fixed.begin(), model.fixed.end(), [&](const FixedBc& bc) {
          return bc.node_set == name && bc.dofs[static_cast<std::size_t>(axis)];
        })) {
      axes.push_back(axis);
    }
  }
  return axes;
}

double model_fraction(const Model& model) {
  return std::pow(0.5, static_cast<double>(symmetry_axes(model).size()));
}

} // namespace dermadyn::solver
