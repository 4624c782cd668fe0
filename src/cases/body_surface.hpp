#pragma once
/// @file body_surface.hpp
/// Triangulated surfaces of the rigid bodies for ParaView: each body's exact signed distance
/// (solver/rigid_surface.hpp) sampled on a grid around it and contoured at zero (VTK's flying
/// edges). Infinite shapes (planes, plates, tubes) are cut to the box around the model.

#include "solver/model.hpp"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace dermadyn::cases {

/// Samples per axis of the grid a surface is contoured on.
inline constexpr int kBodySurfaceSamples = 48;

/// The surfaces of every body of `model` moved by `displacement_mm` (one per body, in order),
/// with cell data `body_id` (1-based, Model::bodies order).
[[nodiscard]] vtkSmartPointer<vtkPolyData>
body_surfaces(const solver::Model& model, const std::vector<tensor::Vec3>& displacement_mm);

} // namespace dermadyn::cases
