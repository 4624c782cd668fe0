#include "cases/lsdyna_rigid_shells.hpp"

#include "io/lsdyna_tags.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <sstream>
#include <vector>

namespace dermadyn::cases {
namespace {

using tensor::Vec3;

/// A point of a profile of revolution: radius from the axis and height along it.
struct RadiusHeight {
  double r;
  double h;
};

/// An orthonormal frame whose third axis is `axis`.
struct Frame {
  Vec3 origin;
  Vec3 e1;
  Vec3 e2;
  Vec3 axis;

  Frame(const Vec3& o, const Vec3& a)
      : origin(o), e1(solver::any_normal(a)), e2(a.cross(e1)), axis(a) {}
  [[nodiscard]] Vec3 at(double r, double h, double angle) const {
    return origin + h * axis + r * (std::cos(angle) * e1 + std::sin(angle) * e2);
  }
};

/// A profile built point by point; a point equal to the last one is dropped.
class Profile {
public:
  void add(double r, double h) {
    if (!points_.empty() && std::abs(points_.back().r - r) < 1e-9 &&
        std::abs(points_.back().h - h) < 1e-9) {
      return;
    }
    points_.push_back({std::max(r, 0.0), h});
  }
  /// From (r0, h0) to (r1, h1) in `steps` equal steps (the first point included).
  void line(double r0, double h0, double r1, double h1, int steps) {
    for (int i = 0; i <= steps; ++i) {
      const double s = double(i) / steps;
      add(r0 + s * (r1 - r0), h0 + s * (h1 - h0));
    }
  }
  /// The arc of radius `radius` about (rc, hc) from angle a0 to a1 (radians, from the radial
  /// direction towards +h), `steps` steps; nothing for a zero radius but its end point.
  void arc(double rc, double hc, double radius, double a0, double a1, int steps) {
    if (steps == 0) {
      add(rc + radius * std::cos(a1), hc + radius * std::sin(a1));
      return;
    }
    for (int i = 0; i <= steps; ++i) {
      const double a = a0 + (a1 - a0) * double(i) / steps;
      add(rc + radius * std::cos(a), hc + radius * std::sin(a));
    }
  }
  [[nodiscard]] const std::vector<RadiusHeight>& points() const { return points_; }

private:
  std::vector<RadiusHeight> points_;
};

int steps_for(double length, double size) {
  return std::max(2, static_cast<int>(std::ceil(length / size)));
}

/// The profile revolved about the frame's axis in kShellSegments segments; a point on the
/// axis is one node, and the shells beside it are triangles.
ShellMesh revolve(const Frame& f, const Profile& profile) {
  ShellMesh m;
  std::vector<std::vector<int>> rings;
  for (const RadiusHeight& p : profile.points()) {
    std::vector<int> ring;
    const int count = p.r < 1e-9 ? 1 : kShellSegments;
    for (int j = 0; j < count; ++j) {
      ring.push_back(static_cast<int>(m.nodes_mm.size()));
      m.nodes_mm.push_back(f.at(p.r, p.h, 2.0 * std::numbers::pi * j / kShellSegments));
    }
    rings.push_back(std::move(ring));
  }
  for (std::size_t k = 0; k + 1 < rings.size(); ++k) {
    const std::vector<int>& a = rings[k];
    const std::vector<int>& b = rings[k + 1];
    for (int j = 0; j < kShellSegments; ++j) {
      const int jn = (j + 1) % kShellSegments;
      if (a.size() == 1 && b.size() == 1) {
        continue;
      }
      if (a.size() == 1) {
        m.shells.push_back({a[0], b[j], b[jn], b[jn]});
      } else if (b.size() == 1) {
        m.shells.push_back({a[j], a[jn], b[0], b[0]});
      } else {
        m.shells.push_back({a[j], a[jn], b[jn], b[j]});
      }
    }
  }
  return m;
}

/// The extent's largest radius from the frame's axis, and its smallest and largest height.
struct Reach {
  double radius = 0.0;
  double low = 0.0;
  double high = 0.0;
};

Reach reach(const Frame& f, std::span<const Vec3> nodes) {
  Reach r{0.0, INFINITY, -INFINITY};
  for (const Vec3& x : nodes) {
    const Vec3 rel = x - f.origin;
    const double h = rel.dot(f.axis);
    r.radius = std::max(r.radius, (rel - h * f.axis).norm());
    r.low = std::min(r.low, h);
    r.high = std::max(r.high, h);
  }
  return r;
}

double margin(const Reach& r) {
  return 0.1 * std::max(r.radius, r.high - r.low) + 2.0;
}

struct MeshOf {
  std::span<const Vec3> extent;

  ShellMesh operator()(const solver::Sphere& s) const {
    Profile p;
    const int n = kShellSegments / 2;
    p.arc(0.0, 0.0, s.radius_mm, -0.5 * std::numbers::pi, 0.5 * std::numbers::pi, n);
    return revolve(Frame(s.centre_mm, Vec3::UnitZ()), p);
  }
  ShellMesh operator()(const solver::Cylinder& c) const {
    // The front face (h = 0) out to the edge, the rounded edge, the side, the back.
    const double R = c.radius_mm;
    const double re = c.edge_radius_mm;
    const double L = c.length_mm;
    const double size = R / 8.0;
    const int arc_steps = re > 0.0 ? steps_for(0.5 * std::numbers::pi * re, size) : 0;
    Profile p;
    p.line(0.0, 0.0, R - re, 0.0, steps_for(R - re, size));
    p.arc(R - re, -re, re, 0.5 * std::numbers::pi, 0.0, arc_steps);
    p.line(R, -re, R, -(L - re), steps_for(L - 2.0 * re, 2.0 * size));
    p.arc(R - re, -(L - re), re, 0.0, -0.5 * std::numbers::pi, arc_steps);
    p.line(R - re, -L, 0.0, -L, steps_for(R - re, size));
    return revolve(Frame(c.face_centre_mm, c.axis), p);
  }
  ShellMesh operator()(const solver::Plane& pl) const {
    // A square patch about the extent's centre projected onto the plane.
    Vec3 centre = Vec3::Zero();
    for (const Vec3& x : extent) {
      centre += x;
    }
    centre /= std::max<double>(1.0, double(extent.size()));
    centre -= pl.normal.dot(centre - pl.point_mm) * pl.normal;
    const Frame f(centre, pl.normal);
    const Reach r = reach(f, extent);
    const double half = r.radius + margin(r);
    const int n = 24;
    ShellMesh m;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const double u = -half + 2.0 * half * i / n;
        const double v = -half + 2.0 * half * j / n;
        m.nodes_mm.push_back(f.origin + u * f.e1 + v * f.e2);
      }
    }
    const auto id = [](int i, int j) { return i * (n + 1) + j; };
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        m.shells.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
    return m;
  }
  ShellMesh operator()(const solver::HolePlate& pl) const {
    // Up the hole's wall, round its edge, out along the face (h = 0; the solid is below).
    const Frame f(pl.point_mm, pl.normal);
    const Reach r = reach(f, extent);
    const double rh = pl.hole_radius_mm;
    const double re = pl.edge_radius_mm;
    const double depth = std::max(re, 0.5 * rh);
    const double outer = std::max(r.radius + margin(r), rh + re + 1.0);
    Profile p;
    p.line(rh, -re - depth, rh, -re, steps_for(depth, 0.125 * rh));
    if (re > 0.0) {
      p.arc(rh + re, -re, re, std::numbers::pi, 0.5 * std::numbers::pi,
            steps_for(0.5 * std::numbers::pi * re, 0.125 * rh));
    }
    p.line(rh + re, 0.0, outer, 0.0, steps_for(outer - rh - re, 0.125 * rh));
    return revolve(f, p);
  }
  ShellMesh operator()(const solver::Tube& t) const {
    const Frame f(t.point_mm, t.axis);
    const Reach r = reach(f, extent);
    const double m = margin(r);
    Profile p;
    p.line(t.inner_radius_mm, r.low - m, t.inner_radius_mm, r.high + m,
           steps_for(r.high - r.low + 2.0 * m, 0.25 * t.inner_radius_mm));
    return revolve(f, p);
  }
};

} // namespace

ShellMesh rigid_shell_mesh(const solver::Shape& shape, std::span<const tensor::Vec3> extent_mm,
                           double thickness_mm) {
  ShellMesh m = std::visit(MeshOf{extent_mm}, shape);
  // Along the gradient to distance -t/2; a node on a sharp edge (a flat cylinder's rim) is
  // moved along each face's normal in turn.
  const Vec3 none = Vec3::Zero();
  const double target = -0.5 * thickness_mm;
  for (Vec3& x : m.nodes_mm) {
    for (int pass = 0; pass < 3; ++pass) {
      const solver::SurfaceDistance d = solver::distance(shape, x, none);
      if (std::abs(d.distance_mm - target) < 1e-12) {
        break;
      }
      x -= (d.distance_mm - target) * d.normal;
    }
  }
  return m;
}

} // namespace dermadyn::cases

namespace dermadyn::cases {
namespace {

std::vector<double> shape_numbers(const solver::Shape& shape) {
  const auto vec = [](const Vec3& v) { return std::vector<double>{v(0), v(1), v(2)}; };
  const auto join = [](std::vector<double> a, std::initializer_list<double> b) {
    a.insert(a.end(), b);
    return a;
  };
  if (const auto* s = std::get_if<solver::Sphere>(&shape)) {
    return join(vec(s->centre_mm), {s->radius_mm});
  }
  if (const auto* c = std::get_if<solver::Cylinder>(&shape)) {
    return join(join(vec(c->face_centre_mm), {c->axis(0), c->axis(1), c->axis(2)}),
                {c->radius_mm, c->length_mm, c->edge_radius_mm});
  }
  if (const auto* p = std::get_if<solver::Plane>(&shape)) {
    return join(vec(p->point_mm), {p->normal(0), p->normal(1), p->normal(2)});
  }
  if (const auto* h = std::get_if<solver::HolePlate>(&shape)) {
    return join(join(vec(h->point_mm), {h->normal(0), h->normal(1), h->normal(2)}),
                {h->hole_radius_mm, h->edge_radius_mm});
  }
  const auto& t = std::get<solver::Tube>(shape);
  return join(join(vec(t.point_mm), {t.axis(0), t.axis(1), t.axis(2)}), {t.inner_radius_mm});
}

} // namespace

std::vector<std::string> shape_tag(const solver::Shape& shape) {
  return io::tag_lines(io::kShapeTag, solver::shape_kind(shape), shape_numbers(shape));
}

std::optional<solver::Shape> parse_shape_tag(std::span<const std::string_view> comments,
                                             double length_mm) {
  const std::optional<io::CommentTag> tag = io::read_tag(comments, io::kShapeTag);
  if (!tag) {
    return std::nullopt;
  }
  const std::string& kind = tag->kind;
  const std::vector<double>& v = tag->values;
  const auto need = [&](std::size_t n) {
    if (v.size() != n) {
      throw std::invalid_argument(
          fmt::format("expected a {} tag with {} numbers, found {}", kind, n, v.size()));
    }
  };
  const auto point = [&](std::size_t i) {
    return Vec3(v[i] * length_mm, v[i + 1] * length_mm, v[i + 2] * length_mm);
  };
  const auto axis = [&](std::size_t i) { return Vec3(v[i], v[i + 1], v[i + 2]); };
  if (kind == "sphere") {
    need(4);
    return solver::Sphere{point(0), v[3] * length_mm};
  }
  if (kind == "cylinder") {
    need(9);
    return solver::Cylinder{point(0), axis(3), v[6] * length_mm, v[7] * length_mm,
                            v[8] * length_mm};
  }
  if (kind == "plane") {
    need(6);
    return solver::Plane{point(0), axis(3)};
  }
  if (kind == "hole-plate") {
    need(8);
    return solver::HolePlate{point(0), axis(3), v[6] * length_mm, v[7] * length_mm};
  }
  if (kind == "tube") {
    need(7);
    return solver::Tube{point(0), axis(3), v[6] * length_mm};
  }
  throw std::invalid_argument(fmt::format(
      "expected a shape sphere, cylinder, plane, hole-plate or tube, found '{}'", kind));
}

} // namespace dermadyn::cases
