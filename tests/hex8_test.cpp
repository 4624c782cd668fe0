// Hex8: the one-point mean gradient, the patch test on a distorted mesh, hourglass shapes; the
// 2x2x2 quadrature and forces of the selectively reduced element.
#include "material/material.hpp"
#include "mesh/block_generator.hpp"
#include "solver/hex8.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <random>

namespace dermadyn::solver {
namespace {

using tensor::Mat3;
using tensor::Vec3;

Nodes8 nodes_of(const mesh::Mesh& m, const mesh::Hex8& e, const std::vector<Vec3>& coordinates) {
  Nodes8 x;
  for (std::size_t a = 0; a < 8; ++a) {
    x[a] = coordinates[static_cast<std::size_t>(e[a])];
  }
  (void)m;
  return x;
}

Nodes8 distorted_hex() {
  const mesh::Mesh m = mesh::block_mesh({});
  Nodes8 x = nodes_of(m, m.blocks[0].elements[0], m.coordinates_mm);
  const std::array<Vec3, 8> shift{Vec3(0.1, -0.05, 0.02),  Vec3(0.2, 0.1, -0.1),
                                  Vec3(-0.1, 0.15, 0.05),  Vec3(0.05, -0.1, 0.1),
                                  Vec3(-0.05, 0.1, -0.15), Vec3(0.1, 0.0, 0.2),
                                  Vec3(0.15, 0.2, 0.1),    Vec3(-0.1, -0.05, 0.05)};
  for (std::size_t a = 0; a < 8; ++a) {
    x[a] = 2.0 * x[a] + shift[a];
  }
  return x;
}

/// A 3x3x3 block of 1 mm elements whose interior nodes are moved at random by up to 0.25 mm,
/// and which nodes are interior.
std::pair<mesh::Mesh, std::vector<bool>> distorted_block(unsigned seed) {
  mesh::Mesh m = mesh::block_mesh({Vec3::Zero(), Vec3(3, 3, 3), {3, 3, 3}, 0, "patch"});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  std::vector<bool> interior(static_cast<std::size_t>(m.node_count()), false);
  for (int n = 0; n < m.node_count(); ++n) {
    const Vec3& p = m.coordinates_mm[static_cast<std::size_t>(n)];
    interior[static_cast<std::size_t>(n)] = (p.array() > 0.5).all() && (p.array() < 2.5).all();
    if (interior[static_cast<std::size_t>(n)]) {
      m.coordinates_mm[static_cast<std::size_t>(n)] += Vec3(u(rng), u(rng), u(rng));
    }
  }
  return {std::move(m), std::move(interior)};
}

TEST(Hex8, UnitCubeGradientAndLength) {
  const mesh::Mesh m = mesh::block_mesh({});
  const Nodes8 x = nodes_of(m, m.blocks[0].elements[0], m.coordinates_mm);
  const Hex8Gradient g = hex8_gradient(x);
  EXPECT_NEAR(g.volume_mm3, 1.0, 1e-15);
  for (std::size_t a = 0; a < 8; ++a) {
    EXPECT_LE((g.b[a] - 0.25 * Vec3(kXi[a], kEta[a], kZeta[a])).norm(), 1e-15);
  }
  EXPECT_NEAR(characteristic_length(x, g.volume_mm3), 1.0, 1e-15);
}

TEST(Hex8, BulkViscosityActsOnCompressionNotOnRoundOffAtRest) {
  // A 1 mm cube (step length 1/sqrt(3) mm) with the skin's wave speed at rest, 135 mm/ms:
  // its rate c / l is 234 /ms; the floor is 1e-12 of it.
  const mesh::Mesh m = mesh::block_mesh({});
  const Hex8Gradient g = hex8_gradient(nodes_of(m, m.blocks[0].elements[0], m.coordinates_mm));
  double bb = 0.0;
  for (const Vec3& b : g.b) {
    bb += b.squaredNorm();
  }
  const double rate = 135.0 * std::sqrt(2.0 * bb) / g.volume_mm3;
  EXPECT_NEAR(rate, 135.0 * std::sqrt(3.0), 1e-12);
  EXPECT_FALSE(compressing_beyond_rest(-5e-15, 135.0, g.volume_mm3, bb)); // round-off
  EXPECT_FALSE(compressing_beyond_rest(-0.5e-12 * rate, 135.0, g.volume_mm3, bb));
  EXPECT_TRUE(compressing_beyond_rest(-2e-12 * rate, 135.0, g.volume_mm3, bb));
  EXPECT_TRUE(compressing_beyond_rest(-1.0, 135.0, g.volume_mm3, bb)); // 1 /ms
  EXPECT_FALSE(compressing_beyond_rest(1.0, 135.0, g.volume_mm3, bb)); // expanding
  EXPECT_FALSE(compressing_beyond_rest(0.0, 135.0, g.volume_mm3, bb));
}

TEST(Hex8, MeanGradientIsExactForLinearFieldsOnADistortedHex) {
  // sum_a b_a = 0 and sum_a x_a (x) b_a = V I: F of a linear field is exact.
  const Nodes8 x = distorted_hex();
  const Hex8Gradient g = hex8_gradient(x);
  Vec3 sum = Vec3::Zero();
  Mat3 moment = Mat3::Zero();
  for (std::size_t a = 0; a < 8; ++a) {
    sum += g.b[a];
    moment += x[a] * g.b[a].transpose();
  }
  EXPECT_LE(sum.norm(), 1e-14);
  EXPECT_LE((moment - g.volume_mm3 * Mat3::Identity()).norm(), 1e-13);
  // The volume derivative: b_a = dV/dx_a, checked by central differences.
  for (std::size_t a = 0; a < 8; ++a) {
    for (int d = 0; d < 3; ++d) {
      Nodes8 plus = x;
      Nodes8 minus = x;
      plus[a](d) += 1e-6;
      minus[a](d) -= 1e-6;
      const double derivative =
          (hex8_gradient(plus).volume_mm3 - hex8_gradient(minus).volume_mm3) / 2e-6;
      EXPECT_NEAR(g.b[a](d), derivative, 1e-8);
    }
  }
}

TEST(Hex8, ClosedFormEqualsExactQuadratureOnDistortedHexes) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  for (int trial = 0; trial < 200; ++trial) {
    Nodes8 x;
    for (std::size_t a = 0; a < 8; ++a) {
      x[a] = Vec3(0.5 * (kXi[a] + 1) + u(rng), 0.5 * (kEta[a] + 1) + u(rng),
                  0.5 * (kZeta[a] + 1) + u(rng)) *
             (1.0 + trial * 0.01);
    }
    const Hex8Gradient closed = hex8_gradient(x);
    const Hex8Gradient exact = hex8_gradient_by_quadrature(x);
    EXPECT_NEAR(closed.volume_mm3, exact.volume_mm3, 1e-13 * exact.volume_mm3);
    for (std::size_t a = 0; a < 8; ++a) {
      EXPECT_LE((closed.b[a] - exact.b[a]).norm(), 1e-13 * exact.b[a].norm());
    }
  }
}

TEST(Hex8, HourglassShapesAreOrthogonalToLinearFields) {
  const Nodes8 x = distorted_hex();
  const Hex8Gradient g = hex8_gradient(x);
  const std::array<Nodal8, 4> gamma = hourglass_shapes(x, g);
  const Mat3 A = (Mat3() << 0.3, -0.2, 0.1, 0.05, 0.4, -0.3, 0.2, 0.1, -0.1).finished();
  const Vec3 c(1.0, -2.0, 0.5);
  for (const Nodal8& mode : gamma) {
    Vec3 linear = Vec3::Zero();
    double gamma_gamma = 0.0;
    for (std::size_t a = 0; a < 8; ++a) {
      linear += mode[a] * (c + A * x[a]);
      gamma_gamma += mode[a] * mode[a];
    }
    EXPECT_LE(linear.norm(), 1e-13);
    EXPECT_GT(gamma_gamma, 1.0); // and it does see a non-linear (hourglass) field
  }
}

TEST(Hex8, PatchTestOnADistortedMeshGivesUniformStress) {
  // A 3x3x3 block with randomly moved interior nodes under x = c + A X: every element has F = A
  // and the same stress, and the internal force at every interior node vanishes.
  const auto [m, interior] = distorted_block(2);
  const Mat3 A = (Mat3() << 1.2, 0.05, 0.0, -0.03, 0.9, 0.02, 0.01, 0.04, 0.95).finished();
  std::vector<Vec3> current;
  for (const Vec3& X : m.coordinates_mm) {
    current.push_back(Vec3(0.1, 0.2, -0.1) + A * X);
  }
  const material::Material law = test::skin("skin-average", test::kElastic);
  std::vector<double> state = material::state_layout(law).initial_state();
  std::vector<double> next = state;
  std::vector<Vec3> force(current.size(), Vec3::Zero());
  Mat3 first = Mat3::Zero();
  bool have_first = false;
  test::Worst worst("patch test: stress spread and interior force / (|sigma| h^2)");
  for (const mesh::Hex8& e : m.blocks[0].elements) {
    const Hex8Gradient reference = hex8_gradient(nodes_of(m, e, m.coordinates_mm));
    const Nodes8 x = nodes_of(m, e, current);
    const Mat3 F = deformation_gradient(x, reference);
    EXPECT_LE((F - A).norm(), 1e-13);
    const Mat3 sigma = material::update(law, F, 0.0, state, next).cauchy_MPa;
    if (!have_first) {
      first = sigma;
      have_first = true;
    }
    EXPECT_LE((sigma - first).norm(), 1e-10 * first.norm());
    worst.add((sigma - first).norm() / first.norm());
    const auto f = internal_forces(sigma, hex8_gradient(x));
    for (std::size_t a = 0; a < 8; ++a) {
      force[static_cast<std::size_t>(e[a])] += f[a];
    }
  }
  for (std::size_t n = 0; n < force.size(); ++n) {
    if (interior[n]) {
      EXPECT_LE(force[n].norm(), 1e-10 * first.norm()) << "node " << n;
      worst.add(force[n].norm() / first.norm());
    }
  }
}

TEST(Hex8, SelectiveForcesPassThePatchTestOnADistortedMesh) {
  // x = c + A X on a 3x3x3 block with moved interior nodes: F = A at every Gauss point, the
  // element forces equal sigma b_a, and the interior nodes' forces vanish.
  const auto [m, interior] = distorted_block(4);
  const Mat3 A = (Mat3() << 1.2, 0.05, 0.0, -0.03, 0.9, 0.02, 0.01, 0.04, 0.95).finished();
  const Mat3 sigma = (Mat3() << 0.4, 0.1, -0.05, 0.1, -0.2, 0.03, -0.05, 0.03, 0.7).finished();
  std::array<Mat3, 8> cauchy;
  cauchy.fill(sigma);
  std::vector<Vec3> force(static_cast<std::size_t>(m.node_count()), Vec3::Zero());
  test::Worst worst("selective patch test: |F_p - A| and interior force / (|sigma| h^2)");
  for (const mesh::Hex8& e : m.blocks[0].elements) {
    const Nodes8 X = nodes_of(m, e, m.coordinates_mm);
    Nodes8 x;
    for (std::size_t a = 0; a < 8; ++a) {
      x[a] = Vec3(0.1, 0.2, -0.1) + A * X[a];
    }
    const Hex8Quadrature q = hex8_quadrature(X);
    const std::array<Mat3, 8> F = point_deformation_gradients(x, q);
    for (const Mat3& Fp : F) {
      EXPECT_LE((Fp - A).norm(), 1e-13);
      worst.add((Fp - A).norm());
    }
    const Hex8Gradient g = hex8_gradient(x);
    const auto f = selective_forces(F, cauchy, q, g, g.volume_mm3 / hex8_gradient(X).volume_mm3);
    for (std::size_t a = 0; a < 8; ++a) {
      EXPECT_LE((f[a] - sigma * g.b[a]).norm(), 1e-12 * sigma.norm()) << "node " << a;
      force[static_cast<std::size_t>(e[a])] += f[a];
    }
  }
  for (std::size_t n = 0; n < force.size(); ++n) {
    if (interior[n]) {
      EXPECT_LE(force[n].norm(), 1e-12 * sigma.norm()) << "node " << n;
      worst.add(force[n].norm() / sigma.norm());
    }
  }
}

} // namespace
} // namespace dermadyn::solver
