#pragma once
/// @file rigid_surface.hpp
/// Analytic rigid surfaces as exact signed distance functions: sphere, flat-faced cylinder with
/// an edge radius (a hemispherical tip when the edge radius equals the radius), plane, plane
/// with a circular hole (clamp plates) and tube (the inside of a cylinder). Each describes a
/// solid; distance() is negative inside it, and its gradient (the unit outward normal) is the
/// direction a penetrating node is pushed. Rounded corners use the exact distance to the
/// intersection of two perpendicular half-spaces offset by the edge radius (Quilez's rounded
/// box), so the field, and the penalty force k d grad d, is conservative.

#include "tensor/tensor.hpp"

#include <string>
#include <variant>

namespace dermadyn::solver {

struct Sphere {
  tensor::Vec3 centre_mm;
  double radius_mm;
};

/// A cylinder whose front face looks along `axis` (unit), the centre of the front face at
/// `face_centre_mm`, extending `length_mm` behind it; both ends rounded with `edge_radius_mm`
/// (0 <= edge radius <= radius, <= length / 2).
struct Cylinder {
  tensor::Vec3 face_centre_mm;
  tensor::Vec3 axis;
  double radius_mm;
  double length_mm;
  double edge_radius_mm;
};

/// The half-space behind a plane; `normal` (unit) points out of the solid.
struct Plane {
  tensor::Vec3 point_mm;
  tensor::Vec3 normal;
};

/// A plate: the half-space behind a plane less a cylindrical hole of `hole_radius_mm` about
/// the normal through `point_mm`; the hole's edge rounded with `edge_radius_mm`.
struct HolePlate {
  tensor::Vec3 point_mm;
  tensor::Vec3 normal;
  double hole_radius_mm;
  double edge_radius_mm;
};

/// Everything outside a cylinder of `inner_radius_mm` about the line through `point_mm` along
/// `axis` (unit): a tube wall that holds material inside it.
struct Tube {
  tensor::Vec3 point_mm;
  tensor::Vec3 axis;
  double inner_radius_mm;
};

using Shape = std::variant<Sphere, Cylinder, Plane, HolePlate, Tube>;

/// Signed distance (mm) and its gradient (unit, pointing out of the solid).
struct SurfaceDistance {
  double distance_mm;
  tensor::Vec3 normal;
};

/// Distance from x to the shape moved by `offset_mm` (the body's displacement).
[[nodiscard]] SurfaceDistance distance(const Shape& shape, const tensor::Vec3& x_mm,
                                       const tensor::Vec3& offset_mm);

/// Throws std::invalid_argument for a non-unit axis or normal, or non-positive or inconsistent
/// radii and lengths; `name` leads the message.
void validate(const Shape& shape, const std::string& name);

/// A unit vector normal to the unit vector `axis` (the radial direction of a point on an axis,
/// where any choice gives the same distance; the first axis of a frame about `axis`).
[[nodiscard]] tensor::Vec3 any_normal(const tensor::Vec3& axis);
/// "sphere", "cylinder", "plane", "hole-plate" or "tube".
[[nodiscard]] const char* shape_kind(const Shape& shape);

} // namespace dermadyn::solver
