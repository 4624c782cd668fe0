#pragma once
/// @file layered_cylinder.hpp
/// A quarter cylinder of tied tissue layers (skin on top, then adipose, muscle...) for impact
/// on a body region (the source's ch. 7 sub-system): elements of `fine_size_mm` under and
/// around the impactor out to `fine_radius_mm`, graded to `coarse_size_mm` at the model's edge
/// and, below the skin, growing downwards to about `coarse_size_mm` at the base.

#include "mesh/planform.hpp"

namespace dermadyn::mesh {

struct TissueLayer {
  std::string name; ///< block name; its nodes are the set `<name>_nodes`
  int material;
  double thickness_mm;
  /// Least element thickness in this layer (0: the grading's). Below the top layer only: the
  /// layer's elements start at this thickness where the grading would make them thinner and
  /// grow from there as the grading does. A thicker first element raises the stable step of a
  /// stiff layer (nearly incompressible muscle) without touching the layers above it.
  double min_element_thickness_mm = 0.0;
};

struct LayeredCylinderSpec {
  double radius_mm;
  double fine_radius_mm;
  double fine_size_mm = 1.0;
  double coarse_size_mm = 4.0;
  std::vector<TissueLayer> layers; ///< top (skin) first
  int min_top_elements = 2;        ///< elements through the top layer
  /// Element thickness through the top layer and at the top of the layers below it, from
  /// which they grow downwards (0: fine_size_mm).
  double thickness_size_mm = 0.0;
  /// Moves every node by z_shift(x, y) (a domed body surface); empty: flat.
  std::function<double(double, double)> z_shift = {};
};

/// Node sets of extrude() (top = the skin surface, bottom = the base, outer = the edge, circle
/// = the fine region's rim) and per layer `<name>_nodes`. A fine radius within one fine element
/// of the radius (or beyond it) makes the whole disc fine. Throws std::invalid_argument for no
/// layers, a non-positive thickness, a negative least element thickness (or one on the top
/// layer), a fine radius <= 0 or sizes not positive with
/// fine <= coarse.
[[nodiscard]] Mesh layered_cylinder(const LayeredCylinderSpec& spec);

} // namespace dermadyn::mesh
