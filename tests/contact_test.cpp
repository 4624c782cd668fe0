// Rigid surfaces and penalty contact: the distance functions against brute force, Hertz contact
// of a sphere on a thick block, energy of a bouncing sphere, and Coulomb friction on a plane.
#include "mesh/block_generator.hpp"
#include "solver/explicit_solver.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <numbers>
#include <omp.h>

namespace dermadyn::solver {
namespace {

using tensor::Vec3;

/// The gradient of `shape`'s distance by central differences.
Vec3 numerical_gradient(const Shape& shape, const Vec3& x) {
  Vec3 g;
  const double h = 1e-6;
  for (int d = 0; d < 3; ++d) {
    Vec3 a = x;
    Vec3 b = x;
    a(d) += h;
    b(d) -= h;
    g(d) = (distance(shape, a, Vec3::Zero()).distance_mm -
            distance(shape, b, Vec3::Zero()).distance_mm) /
           (2 * h);
  }
  return g;
}

TEST(RigidSurface, DistancesAtKnownPointsAndNormalsAreTheirGradients) {
  const Sphere sphere{Vec3(0, 0, 5), 2.0};
  EXPECT_NEAR(distance(sphere, Vec3(0, 0, 0), Vec3::Zero()).distance_mm, 3.0, 1e-14);
  EXPECT_NEAR(distance(sphere, Vec3(0, 0, 0), Vec3(0, 0, -4)).distance_mm, -1.0, 1e-14);
  // Hemispherical tip: a cylinder whose edge radius is its radius.
  const Cylinder tip{Vec3(0, 0, 0), Vec3(0, 0, -1), 6.35, 50.0, 6.35};
  EXPECT_NEAR(distance(tip, Vec3(0, 0, -1), Vec3::Zero()).distance_mm, 1.0, 1e-12);
  EXPECT_NEAR(distance(tip, Vec3(3, 0, -1), Vec3::Zero()).distance_mm,
              std::hypot(3.0, 6.35 + 1.0) - 6.35, 1e-12); // centre of the tip at z = 6.35
  EXPECT_NEAR(distance(tip, Vec3(8, 0, 20), Vec3::Zero()).distance_mm, 8 - 6.35, 1e-12);
  const Cylinder flat{Vec3(0, 0, 0), Vec3(0, 0, -1), 10.0, 20.0, 1.0};
  EXPECT_NEAR(distance(flat, Vec3(4, 3, -0.5), Vec3::Zero()).distance_mm, 0.5, 1e-12);
  EXPECT_NEAR(distance(flat, Vec3(4, 3, 0.5), Vec3::Zero()).distance_mm, -0.5, 1e-12);
  const HolePlate plate{Vec3(0, 0, 0), Vec3(0, 0, 1), 25.4, 1.0};
  EXPECT_NEAR(distance(plate, Vec3(30, 0, 0.5), Vec3::Zero()).distance_mm, 0.5, 1e-12);
  EXPECT_NEAR(distance(plate, Vec3(30, 0, -0.5), Vec3::Zero()).distance_mm, -0.5, 1e-12);
  EXPECT_GT(distance(plate, Vec3(10, 0, -5), Vec3::Zero()).distance_mm, 0.0); // in the hole
  const Tube tube{Vec3::Zero(), Vec3(0, 0, 1), 38.1};
  EXPECT_NEAR(distance(tube, Vec3(0, 40, 7), Vec3::Zero()).distance_mm, -1.9, 1e-12);

  // Normals are unit gradients of the distance everywhere, corners included.
  const std::vector<Shape> shapes{sphere, tip,  flat,
                                  plate,  tube, Plane{Vec3(1, 2, 3), Vec3(0, 0.6, 0.8)}};
  const std::vector<Vec3> points{Vec3(0.3, -0.2, -0.4), Vec3(9.7, 0.5, -0.8),
                                 Vec3(10.4, 1.0, 0.4),  Vec3(24.9, 1.2, -0.7),
                                 Vec3(26.0, -1.0, 0.3), Vec3(5.0, 6.0, 12.0)};
  for (const Shape& s : shapes) {
    for (const Vec3& x : points) {
      const SurfaceDistance d = distance(s, x, Vec3::Zero());
      EXPECT_NEAR(d.normal.norm(), 1.0, 1e-12);
      EXPECT_LT((d.normal - numerical_gradient(s, x)).norm(), 1e-6)
          << shape_kind(s) << " at " << x.transpose();
    }
  }
}

TEST(RigidSurface, RefusesBadGeometry) {
  EXPECT_THROW(validate(Sphere{Vec3::Zero(), -1.0}, "ball"), std::invalid_argument);
  EXPECT_THROW(validate(Cylinder{Vec3::Zero(), Vec3(0, 0, 2), 1, 1, 0}, "c"),
               std::invalid_argument);
  EXPECT_THROW(validate(Cylinder{Vec3::Zero(), Vec3(0, 0, 1), 1, 1, 2}, "c"),
               std::invalid_argument);
  try {
    validate(HolePlate{Vec3::Zero(), Vec3(0, 0, 1), 0.0, 0.0}, "clamp");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clamp"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hole radius"), std::string::npos) << e.what();
  }
}

/// A rigid body with only a name, shape and mass.
RigidBody body(std::string name, Shape shape, double mass_g) {
  RigidBody b;
  b.name = std::move(name);
  b.shape = std::move(shape);
  b.mass_g = mass_g;
  return b;
}

Contact contact(std::string set, int body, double mu_s = 0.0, double mu_d = 0.0) {
  Contact c;
  c.node_set = std::move(set);
  c.body = body;
  c.static_friction = mu_s;
  c.dynamic_friction = mu_d;
  return c;
}

material::Material elastic(double K, double G) {
  return material::LinearViscoelastic({"elastic", "test", 1.0e-3, K, G, G, 1.0e-3});
}

/// A 2 g sphere of radius 5 mm (quarter: 0.5 g) at 1 m/s towards a quarter block of elastic
/// tissue-like material (10 x 10 x 6 mm, base held), `gap` mm above it.
Model bounce(double gap) {
  Model m;
  m.mesh = mesh::block_mesh({Vec3::Zero(), Vec3(10, 10, 6), {10, 10, 6}, 0, "block"});
  m.materials.push_back(elastic(2.0, 0.2));
  m.fixed = {{"x_min", {true, false, false}},
             {"y_min", {false, true, false}},
             {"z_min", {false, false, true}}};
  RigidBody ball = body("ball", Sphere{Vec3(0, 0, 6.0 + 5.0 + gap), 5.0}, 2.0 / 4.0);
  ball.initial_velocity_mm_per_ms = Vec3(0, 0, -1.0);
  ball.fixed_dofs = {true, true, false};
  m.bodies = {ball};
  m.contacts = {contact("z_max", 0)};
  return m;
}

TEST(Contact, SphereBouncingOnABlockConservesEnergy) {
  // A 2 g sphere of radius 5 mm at 1 m/s onto a quarter block of elastic tissue-like material,
  // base held: all energies (kinetic of nodes and sphere, internal, hourglass, bulk viscosity,
  // contact springs) sum to the initial kinetic energy, through impact and after rebound.
  Model m = bounce(0.05);
  m.controls.end_time_ms = 3.0;
  m.controls.history_interval_ms = 0.01;
  ExplicitSolver solver(m);
  const double initial = 0.5 * 0.5 * 1.0;
  test::Worst worst("sphere bounce: |energy sum - initial| / initial");
  double min_velocity = 0.0;
  double max_velocity = -1.0;
  double hourglass = 0.0;
  const RunEnd end = solver.run([&](const HistoryRow& r) {
    const Energy& e = r.energy;
    const double total = e.kinetic + e.internal + e.hourglass + e.bulk_viscous + e.contact;
    worst.relative(total, initial);
    EXPECT_NEAR(total, initial, 0.02 * initial) << "t = " << r.time_ms;
    EXPECT_EQ(e.external_work, initial); // nothing else works on the system
    hourglass = e.hourglass;
    min_velocity = std::min(min_velocity, r.bodies[0].velocity_mm_per_ms(2));
    max_velocity = std::max(max_velocity, r.bodies[0].velocity_mm_per_ms(2));
  });
  ASSERT_EQ(end.reason, RunEnd::Reason::end_time) << end.message;
  // The per-block account (one block here) books the same hourglass energy.
  const std::vector<ExplicitSolver::BlockEnergy> blocks = solver.block_energies();
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].block, "block");
  EXPECT_GT(hourglass, 0.0);
  EXPECT_NEAR(blocks[0].hourglass_mJ, hourglass, 1e-9 * hourglass);
  EXPECT_GT(max_velocity, 0.5); // it bounced back
  EXPECT_DOUBLE_EQ(min_velocity, -1.0);
}

/// Mean x velocity of all nodes (mm/ms).
double mean_x_velocity(const ExplicitSolver& s) {
  double mv = 0.0;
  double mass = 0.0;
  for (std::size_t n = 0; n < s.nodal_mass_g().size(); ++n) {
    mv += s.nodal_mass_g()[n] * s.velocity_mm_per_ms()[n](0);
    mass += s.nodal_mass_g()[n];
  }
  return mv / mass;
}

/// A 4 x 4 x 2 mm block on a fixed plane under gravity g (mm/ms^2), sliding at v0 (mm/ms).
Model sliding_block(double mu_s, double mu_d, const Vec3& g, double v0) {
  Model m;
  m.mesh = mesh::block_mesh({Vec3::Zero(), Vec3(4, 4, 2), {2, 2, 1}, 0, "block"});
  m.materials.push_back(elastic(0.5, 0.1));
  m.bodies = {body("floor", Plane{Vec3::Zero(), Vec3(0, 0, 1)}, 0.0)};
  m.contacts = {contact("z_min", 0, mu_s, mu_d)};
  m.initial_velocities = {{"all", Vec3(v0, 0, 0)}};
  m.controls.gravity_mm_per_ms2 = g;
  m.controls.history_interval_ms = 1.0;
  return m;
}

/// Runs `m` and fits the mean x acceleration (mm/ms^2) between t0 and t1 by least squares.
double fitted_acceleration(ExplicitSolver& solver, double t0, double t1, Energy* last = nullptr) {
  double st = 0, sv = 0, stt = 0, stv = 0, n = 0;
  const RunEnd end = solver.run([&](const HistoryRow& r) {
    if (r.time_ms >= t0 && r.time_ms <= t1) {
      const double v = mean_x_velocity(solver);
      st += r.time_ms;
      sv += v;
      stt += r.time_ms * r.time_ms;
      stv += r.time_ms * v;
      n += 1;
    }
    if (last != nullptr) {
      *last = r.energy;
    }
  });
  EXPECT_EQ(end.reason, RunEnd::Reason::end_time) << end.message;
  return (n * stv - st * sv) / (n * stt - st * st);
}

TEST(Contact, BlockSlidingOnAPlaneDeceleratesAtMuG) {
  const double g = 0.0981; // 10 g: the law is the same, the run ten times shorter
  const double mu = 0.3;
  Model m = sliding_block(mu, mu, Vec3(0, 0, -g), 0.5);
  m.controls.end_time_ms = 15.0;
  ExplicitSolver solver(m);
  Energy last;
  const double a = fitted_acceleration(solver, 2.0, 14.0, &last);
  test::Worst worst("sliding block deceleration vs mu g");
  worst.relative(-a, mu * g);
  EXPECT_NEAR(-a, mu * g, 0.01 * mu * g);
  EXPECT_GT(mean_x_velocity(solver), 0.0); // still sliding at the end
  EXPECT_GT(last.friction, 0.0);
  EXPECT_LT(last.balance_error(), 0.01);
}

TEST(Contact, StaticFrictionHoldsBelowItsLimitAndSlidesAboveIt) {
  // Gravity tilted as on a slope of tan 0.3: held by mu_s = 0.5; with mu_s = 0.2 it slides at
  // g (0.3 - 0.2) (no decay: LS-DYNA's DC = 0 uses the static coefficient).
  const double g = 0.0981;
  const Vec3 tilted = g * Vec3(0.3, 0, -1.0);
  Model held = sliding_block(0.5, 0.1, tilted, 0.0);
  held.controls.end_time_ms = 10.0;
  ExplicitSolver a(held);
  ASSERT_EQ(a.run([](const HistoryRow&) {}).reason, RunEnd::Reason::end_time);

  Model sliding = sliding_block(0.2, 0.1, tilted, 0.0);
  sliding.controls.end_time_ms = 10.0;
  ExplicitSolver b(sliding);
  const double acceleration = fitted_acceleration(b, 2.0, 10.0);
  test::Worst worst("slope: acceleration vs g (tan - mu_s)");
  worst.relative(acceleration, g * 0.1);
  EXPECT_NEAR(acceleration, g * 0.1, 0.02 * g * 0.1);
  // Held: what moves is the creep of the landing bounce (nodes leaving the plane lose their
  // friction for a step), under 1 % of the sliding block's travel.
  EXPECT_LT(std::abs(a.displacement_mm()[0](0)), 0.01 * b.displacement_mm()[0](0));
}

TEST(Contact, SpherePressedIntoAThickBlockFollowsHertz) {
  // A rigid sphere (R = 10 mm) pressed slowly 0.2 mm into a quarter block 20 mm thick and wide
  // on a sliding base, graded to 0.19 mm elements under the sphere; F = 4/3 E* sqrt(R) d^(3/2)
  // (Johnson 1985, eq. 4.22), E* = E / (1 - nu^2) for a rigid indenter, checked for d = 0.1 to
  // 0.2 mm (contact radius 1 to 1.4 mm). Depth is the sphere's travel, so the penalty
  // springs' compliance counts against the law. (A 12 mm block with its base held reads up to
  // 15 % stiffer at 0.4 mm: the layer's thickness, not the contact, is then what is measured.)
  const double G = 0.1;
  const double nu = 0.45;
  const double K = 2.0 * G * (1.0 + nu) / (3.0 * (1.0 - 2.0 * nu));
  const double E_star = 2.0 * G * (1.0 + nu) / (1.0 - nu * nu);
  const double R = 10.0;
  const double depth = 0.2;
  const double H = 20.0;
  const double load_time = 12.0; // ~10 shear-wave transits of the block
  Model m;
  mesh::BlockSpec spec{Vec3::Zero(), Vec3(H, H, H), {20, 20, 20}, 0, "block"};
  spec.grading = {16.0, 16.0, 1.0 / 16.0}; // 0.19 mm under the sphere, 3 mm at the far faces
  m.mesh = mesh::block_mesh(spec);
  m.materials.push_back(elastic(K, G));
  m.fixed = {{"x_min", {true, false, false}},
             {"y_min", {false, true, false}},
             {"z_min", {false, false, true}}};
  RigidBody ball = body("ball", Sphere{Vec3(0, 0, H + R), R}, 0.0);
  ball.motions = {
      {RigidBody::Motion::Kind::displacement, 2, Curve({{0.0, 0.0}, {load_time, -depth}})}};
  m.bodies = {ball};
  m.contacts = {contact("z_max", 0)};
  m.controls.end_time_ms = load_time;
  m.controls.history_interval_ms = load_time / 40.0;
  ExplicitSolver solver(m);
  test::Worst worst("Hertz: force vs 4/3 E* R^1/2 d^3/2, d/R = 0.01-0.02");
  const RunEnd end = solver.run([&](const HistoryRow& r) {
    const double d = -r.bodies[0].displacement_mm(2);
    if (d >= 0.5 * depth - 1e-9) {
      const double hertz = 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(d, 1.5);
      const double force = 4.0 * r.contact_force_N[0](2); // quarter model
      worst.relative(force, hertz);
      EXPECT_NEAR(force, hertz, 0.05 * hertz) << "depth " << d;
    }
  });
  ASSERT_EQ(end.reason, RunEnd::Reason::end_time) << end.message;
}

TEST(Contact, RunEndsWhenTheImpactorStopsOrLeaves) {
  // The bounce of the test above: `stops` ends the run at the first row where the ball's
  // downward velocity has come through zero (at maximum penetration), `leaves` once it moves up
  // with no node touching it; both before the end time.
  const auto run = [](Controls::BodyEnd::When when) {
    Model m = bounce(0.0);
    m.controls.end_time_ms = 10.0;
    m.controls.end_at_body = {0, when};
    ExplicitSolver solver(m);
    std::vector<HistoryRow> rows;
    const RunEnd end = solver.run([&](const HistoryRow& r) { rows.push_back(r); });
    return std::pair{end, rows};
  };
  const auto [stop, stop_rows] = run(Controls::BodyEnd::When::stops);
  ASSERT_EQ(stop.reason, RunEnd::Reason::body_stopped) << stop.message;
  EXPECT_GE(stop_rows.back().bodies[0].velocity_mm_per_ms(2), 0.0);
  EXPECT_LT(stop_rows[stop_rows.size() - 2].bodies[0].velocity_mm_per_ms(2), 0.0);
  EXPECT_LT(stop_rows.back().time_ms, 10.0);
  const auto [left, left_rows] = run(Controls::BodyEnd::When::leaves);
  ASSERT_EQ(left.reason, RunEnd::Reason::body_left) << left.message;
  EXPECT_GT(left_rows.back().time_ms, stop_rows.back().time_ms);
  EXPECT_GT(left_rows.back().bodies[0].velocity_mm_per_ms(2), 0.5); // on its way back up
  EXPECT_EQ(left_rows.back().contact_nodes[0], 0);

  Model bad;
  bad.mesh = mesh::block_mesh({Vec3::Zero(), Vec3(1, 1, 1), {1, 1, 1}, 0, "block"});
  bad.materials.push_back(elastic(2.0, 0.2));
  bad.bodies = {body("plate", Plane{Vec3::Zero(), Vec3(0, 0, -1)}, 0.0)}; // no velocity
  bad.controls.end_at_body = {0, Controls::BodyEnd::When::stops};
  EXPECT_THROW(ExplicitSolver{bad}, std::invalid_argument);
}

} // namespace
} // namespace dermadyn::solver
