#include "validate/reference.hpp"

namespace dermadyn::validate {

const std::vector<TensionGroup>& tension_groups() {
  // Ch. 3 table 4 (reference data skin_tension_experiments): UTS, lam_uts, lam_f.
  static const std::vector<TensionGroup> groups{
      {1, "parallel", {28.3, 6.3, 11}, {1.66, 0.08, 11}, {1.75, 0.14, 11}},
      {75, "parallel", {20.5, 7.8, 5}, {1.52, 0.09, 5}, {1.59, 0.13, 5}},
      {180, "parallel", {25.5, 5.4, 6}, {1.59, 0.09, 6}, {1.65, 0.03, 6}},
      {1, "perpendicular", {22.0, 4.5, 10}, {1.95, 0.15, 10}, {1.99, 0.15, 10}},
      {75, "perpendicular", {16.6, 5.8, 5}, {1.62, 0.05, 5}, {1.69, 0.12, 5}},
      {180, "perpendicular", {20.4, 4.7, 6}, {1.61, 0.05, 6}, {1.67, 0.10, 6}}};
  return groups;
}

double source_tension_nrmse(double rate_per_s) {
  // Ch. 5 (reference data fitting_method): DT with damage 3.08 %, predictions 5.72 % / 34.41 %.
  if (rate_per_s == 180.0) {
    return 0.0308;
  }
  if (rate_per_s == 75.0) {
    return 0.0572;
  }
  if (rate_per_s == 1.0) {
    return 0.3441;
  }
  return -1.0;
}

} // namespace dermadyn::validate
