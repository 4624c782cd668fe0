#pragma once
/// @file response.hpp
/// What every law returns for one point and one step.

#include "tensor/tensor.hpp"

namespace dermadyn::material {

/// Result of one law update at one material point.
struct Response {
  /// Cauchy (true) stress at the end of the step, MPa.
  tensor::Mat3 cauchy_MPa = tensor::Mat3::Zero();
  /// Current dilatational wave speed from the instantaneous elastic tangent, mm/ms.
  double wave_speed_mm_per_ms = 0.0;
  /// Wave speed the hourglass control scales with, mm/ms; 0: wave_speed_mm_per_ms. A law that
  /// splits off its volumetric part returns the deviatoric (shear) one: hourglass modes do not
  /// change the element's volume, so near incompressibility a bulk-based scale would resist
  /// them with K >> G and turn the impact's energy into hourglass work.
  double hourglass_wave_speed_mm_per_ms = 0.0;
  /// Damage variable D in [0, 1]; the stress carries the factor (1 - D).
  double damage = 0.0;
  /// Largest principal stretch reached so far (the damage and failure measure), -.
  double max_stretch = 1.0;
  /// The failure stretch has been reached: the solver erodes the element if the law's erosion
  /// switch is on. A failed point is not an unreliable one.
  bool failed = false;
  /// Drucker stability of the elastic law at this state (tangent of Kirchhoff stress against
  /// logarithmic strain positive definite). False means the response here is unreliable.
  bool drucker_stable = true;
};

} // namespace dermadyn::material
