/// Analytic surfaces for rigid parts of a foreign deck (no dermadyn-shape comment): a plane
/// from the nodes' principal axes, a sphere by the algebraic least-squares fit
/// |x|^2 = 2 c.x + (R^2 - |c|^2), which holds for a cap as well as a whole ball.

#include "cases/lsdyna_tables.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>

namespace dermadyn::cases::deck {

solver::Shape fit_rigid_shape(std::span<const tensor::Vec3> nodes, double half_thickness_mm,
                              const tensor::Vec3& towards_mm) {
  using tensor::Vec3;
  if (nodes.size() < 4) {
    throw std::invalid_argument(
        fmt::format("expected at least 4 nodes to fit a surface, found {}", nodes.size()));
  }
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& x : nodes) {
    centroid += x;
  }
  centroid /= static_cast<double>(nodes.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double size = 0.0;
  for (const Vec3& x : nodes) {
    scatter += (x - centroid) * (x - centroid).transpose();
    size = std::max(size, (x - centroid).norm());
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(scatter);
  const Vec3 normal = axes.eigenvectors().col(0);
  double off_plane = 0.0;
  for (const Vec3& x : nodes) {
    off_plane = std::max(off_plane, std::abs((x - centroid).dot(normal)));
  }
  if (off_plane <= 1e-3 * size) {
    const Vec3 n = (towards_mm - centroid).dot(normal) >= 0.0 ? normal : Vec3(-normal);
    return solver::Plane{centroid + half_thickness_mm * n, n};
  }
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  for (const Vec3& x : nodes) {
    const Eigen::Vector4d row(2.0 * x(0), 2.0 * x(1), 2.0 * x(2), 1.0);
    a += row * row.transpose();
    b += row * x.squaredNorm();
  }
  const Eigen::Vector4d s = a.ldlt().solve(b);
  const Vec3 centre = s.head<3>();
  const double r2 = s(3) + centre.squaredNorm();
  const double radius = r2 > 0.0 ? std::sqrt(r2) : 0.0;
  double off_sphere = radius > 0.0 ? 0.0 : INFINITY;
  for (const Vec3& x : nodes) {
    off_sphere = std::max(off_sphere, std::abs((x - centre).norm() - radius));
  }
  if (off_sphere <= 1e-3 * radius) {
    return solver::Sphere{centre, radius + half_thickness_mm};
  }
  throw std::invalid_argument(fmt::format(
      "expected the nodes on a plane or a sphere within 0.1 %, found them {:.3g} mm off the best "
      "plane and {:.3g} mm off the best sphere (radius {:.3g} mm); a dermadyn-shape comment in "
      "the *PART names another shape",
      off_plane, off_sphere, radius));
}

} // namespace dermadyn::cases::deck
