#include "solver/rigid_surface.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <string>

namespace dermadyn::solver {
namespace {

using tensor::Vec3;

/// Radial distance from the line (origin, axis) and the unit radial direction.
std::pair<double, Vec3> radial(const Vec3& relative, const Vec3& axis) {
  const Vec3 r = relative - relative.dot(axis) * axis;
  const double rho = r.norm();
  return {rho, rho > 0.0 ? Vec3(r / rho) : any_normal(axis)};
}

/// Distance to the intersection of two solids {d1 < 0} and {d2 < 0} with perpendicular unit
/// gradients g1 and g2, its corner rounded with radius r: both offset inwards by r, then the
/// exact box-corner distance, less r.
SurfaceDistance rounded_intersection(double d1, const Vec3& g1, double d2, const Vec3& g2,
                                     double r) {
  const double q1 = d1 + r;
  const double q2 = d2 + r;
  if (q1 > 0.0 && q2 > 0.0) { // nearest to the rounded edge
    const double l = std::hypot(q1, q2);
    return {l - r, (q1 * g1 + q2 * g2) / l};
  }
  return q1 >= q2 ? SurfaceDistance{d1, g1} : SurfaceDistance{d2, g2};
}

void require(bool ok, const std::string& name, const std::string& what, double found) {
  if (!ok) {
    throw std::invalid_argument(
        fmt::format("rigid body {}: expected {}, found {}", name, what, found));
  }
}

void require_unit(const Vec3& v, const std::string& name, const char* what) {
  require(std::abs(v.norm() - 1.0) < 1e-9, name, fmt::format("a unit {}", what), v.norm());
}

struct DistanceTo {
  const Vec3& x;
  const Vec3& offset;

  SurfaceDistance operator()(const Sphere& s) const {
    const Vec3 r = x - (s.centre_mm + offset);
    const double l = r.norm();
    return {l - s.radius_mm, l > 0.0 ? Vec3(r / l) : Vec3::UnitZ()};
  }
  SurfaceDistance operator()(const Cylinder& c) const {
    const Vec3 rel = x - (c.face_centre_mm + offset);
    const double s = rel.dot(c.axis) + 0.5 * c.length_mm; // axial, from the mid-length
    const auto [rho, e_rho] = radial(rel, c.axis);
    const Vec3 e_axial = s >= 0.0 ? c.axis : Vec3(-c.axis);
    return rounded_intersection(rho - c.radius_mm, e_rho, std::abs(s) - 0.5 * c.length_mm, e_axial,
                                c.edge_radius_mm);
  }
  SurfaceDistance operator()(const Plane& p) const {
    return {p.normal.dot(x - (p.point_mm + offset)), p.normal};
  }
  SurfaceDistance operator()(const HolePlate& p) const {
    const Vec3 rel = x - (p.point_mm + offset);
    const auto [rho, e_rho] = radial(rel, p.normal);
    return rounded_intersection(p.normal.dot(rel), p.normal, p.hole_radius_mm - rho, -e_rho,
                                p.edge_radius_mm);
  }
  SurfaceDistance operator()(const Tube& t) const {
    const auto [rho, e_rho] = radial(x - (t.point_mm + offset), t.axis);
    return {t.inner_radius_mm - rho, -e_rho};
  }
};

struct Validate {
  const std::string& name;
  void operator()(const Sphere& s) const {
    require(s.radius_mm > 0.0, name, "a positive sphere radius (mm)", s.radius_mm);
  }
  void operator()(const Cylinder& c) const {
    require_unit(c.axis, name, "cylinder axis");
    require(c.radius_mm > 0.0, name, "a positive cylinder radius (mm)", c.radius_mm);
    require(c.length_mm > 0.0, name, "a positive cylinder length (mm)", c.length_mm);
    require(c.edge_radius_mm >= 0.0 && c.edge_radius_mm <= c.radius_mm &&
                2.0 * c.edge_radius_mm <= c.length_mm,
            name, "an edge radius in [0, min(radius, length / 2)] (mm)", c.edge_radius_mm);
  }
  void operator()(const Plane& p) const { require_unit(p.normal, name, "plane normal"); }
  void operator()(const HolePlate& p) const {
    require_unit(p.normal, name, "plate normal");
    require(p.hole_radius_mm > 0.0, name, "a positive hole radius (mm)", p.hole_radius_mm);
    require(p.edge_radius_mm >= 0.0, name, "a non-negative hole edge radius (mm)",
            p.edge_radius_mm);
  }
  void operator()(const Tube& t) const {
    require_unit(t.axis, name, "tube axis");
    require(t.inner_radius_mm > 0.0, name, "a positive tube radius (mm)", t.inner_radius_mm);
  }
};

} // namespace

Vec3 any_normal(const Vec3& axis) {
  const Vec3 trial = std::abs(axis(0)) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return (trial - trial.dot(axis) * axis).normalized();
}

SurfaceDistance distance(const Shape& shape, const Vec3& x_mm, const Vec3& offset_mm) {
  return std::visit(DistanceTo{x_mm, offset_mm}, shape);
}

void validate(const Shape& shape, const std::string& name) {
  std::visit(Validate{name}, shape);
}

const char* shape_kind(const Shape& shape) {
  constexpr const char* kinds[] = {"sphere", "cylinder", "plane", "hole-plate", "tube"};
  return kinds[shape.index()];
}

} // namespace dermadyn::solver
