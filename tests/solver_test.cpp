// The explicit solver: one skin element against the point driver (appendix A of the source),
// the dilatational wave speed in a bar, and the energy balance.
#include "mesh/block_generator.hpp"
#include "point/driver.hpp"
#include "solver/explicit_solver.hpp"
#include "solver/run_estimate.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <omp.h>
#include <random>

namespace dermadyn::solver {
namespace {

using tensor::Vec3;

/// Unit cube, symmetry on x_min, y_min, z_min, top face pulled along z at `rate_per_s`.
Model single_element(material::Material law, double rate_per_s, double end_ms) {
  Model m;
  m.mesh = mesh::block_mesh({});
  m.materials.push_back(std::move(law));
  m.fixed = {{"x_min", {true, false, false}},
             {"y_min", {false, true, false}},
             {"z_min", {false, false, true}}};
  const double v = rate_per_s * 1.0e-3; // mm/ms on a 1 mm element
  m.velocities = {{"z_max", 2, Curve({{0.0, v}})}};
  m.controls.end_time_ms = end_ms;
  m.controls.history_interval_ms = end_ms / 200.0;
  return m;
}

/// Axial true stress of the driver at `stretch`, by linear interpolation of its rows, on a
/// monotonic path in tension or in compression (the stretch rising or falling row by row).
double driver_stress(const std::vector<point::PointRow>& rows, double stretch) {
  const bool falling = rows.back().stretch < rows.front().stretch;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (falling ? rows[i].stretch <= stretch : rows[i].stretch >= stretch) {
      const double s = (stretch - rows[i - 1].stretch) / (rows[i].stretch - rows[i - 1].stretch);
      return rows[i - 1].true_stress_MPa +
             s * (rows[i].true_stress_MPa - rows[i - 1].true_stress_MPa);
    }
  }
  return rows.back().true_stress_MPa;
}

void single_element_follows_the_point_driver(ElementFormulation formulation) {
  const material::Material law = material::builtin("skin-average");
  point::PathOptions path;
  path.rate_per_s = 180.0;
  path.stretches = {1.7};
  path.steps = 20000;
  const point::PointRun reference = point::run(law, path);
  ASSERT_TRUE(reference.eroded);

  Model model = single_element(law, 180.0, 5.0);
  model.controls.end_at_first_erosion = true;
  model.controls.element_formulation = formulation;
  ExplicitSolver solver(model);
  std::vector<HistoryRow> rows;
  std::vector<double> stretch;
  std::vector<double> stress;
  const RunEnd end = solver.run([&](const HistoryRow& r) {
    rows.push_back(r);
    stretch.push_back(1.0 + solver.displacement_mm()[7](2));
    stress.push_back(solver.cauchy_MPa()[0](2, 2));
  });
  ASSERT_EQ(end.reason, RunEnd::Reason::first_erosion) << end.message;
  test::Worst worst("single element sigma_zz vs point driver, stretch 1.1 to erosion");
  for (std::size_t i = 0; i + 1 < stretch.size(); ++i) {
    if (stretch[i] >= 1.1) {
      const double expected = driver_stress(reference.rows, stretch[i]);
      EXPECT_NEAR(stress[i], expected, 0.005 * expected) << "stretch " << stretch[i];
      worst.relative(stress[i], expected);
    }
  }
  const double failure =
      std::get<material::QlvOgdenDamage>(law).parameters().damage.failure_stretch;
  EXPECT_EQ(solver.eroded()[0], 1);
  EXPECT_GE(stretch.back(), failure);
  EXPECT_LT(stretch.back(), failure + 0.002);
  EXPECT_LT(rows.back().energy.balance_error(), 0.01);
}

TEST(ExplicitSolver, SingleSkinElementFollowsThePointDriverAndErodesAtFailure) {
  single_element_follows_the_point_driver(ElementFormulation::one_point);
}

TEST(ExplicitSolver, SelectiveSingleElementFollowsThePointDriverAndErodesAtFailure) {
  // Uniform stretch: every Gauss point sees the same F, so the fully integrated element
  // gives the one-point answer.
  single_element_follows_the_point_driver(ElementFormulation::selective_reduced);
}

/// A free linear-elastic unit cube set moving in the hourglass mode u = A (eta zeta, -xi zeta, 0)
/// (nodal speeds 1e-3 mm/ms), without hourglass control: the time at which node 0's x velocity
/// first comes through zero (a quarter period), or -1 if it has not by `end_ms`.
double hourglass_quarter_period(ElementFormulation formulation, double G, double rho,
                                double end_ms) {
  Model m;
  m.mesh = mesh::block_mesh({});
  m.materials.push_back(
      material::LinearViscoelastic({"elastic", "test", rho, 2.0 * G / 3.0, G, G, 1.0e-3}));
  for (int n = 0; n < 8; ++n) {
    const Vec3 s = 2.0 * m.mesh.coordinates_mm[static_cast<std::size_t>(n)] - Vec3(1, 1, 1);
    m.mesh.node_sets.push_back({"node" + std::to_string(n), {n}});
    m.initial_velocities.push_back(
        {"node" + std::to_string(n), 1.0e-3 * Vec3(s(1) * s(2), -s(0) * s(2), 0.0)});
  }
  m.controls.element_formulation = formulation;
  m.controls.hourglass_coefficient = 0.0;
  m.controls.bulk_viscosity_linear = 0.0;
  m.controls.bulk_viscosity_quadratic = 0.0;
  // About 500 steps a period: the central-difference frequency error (omega dt)^2 / 24 is 1e-5.
  m.controls.time_step_safety = 0.02;
  m.controls.end_time_ms = end_ms;
  m.controls.history_interval_ms = 1.0e-9; // every cycle
  ExplicitSolver solver(m);
  double previous_t = 0.0;
  double previous_v = solver.velocity_mm_per_ms()[0](0);
  double crossing = -1.0;
  double previous_row = 0.0;
  solver.run([&](const HistoryRow& r) {
    // The velocities of a row at t(n+1) are v(n+1/2): they belong to the middle of the step.
    const double t = 0.5 * (previous_row + r.time_ms);
    previous_row = r.time_ms;
    const double v = solver.velocity_mm_per_ms()[0](0);
    if (crossing < 0.0 && r.time_ms > 0.0 && v * previous_v <= 0.0 && previous_v != 0.0) {
      crossing = previous_t + (t - previous_t) * previous_v / (previous_v - v);
    }
    previous_t = t;
    previous_v = v;
  });
  return crossing;
}

TEST(ExplicitSolver, SelectiveElementResistsTheHourglassModeAtItsAnalyticFrequency) {
  // u = (a eta zeta, b xi zeta, c xi eta) on the unit cube has no normal strain (F-bar changes
  // nothing) and eps_xy = (a + b) zeta, eps_xz = (a + c) eta, eps_yz = (b + c) xi: the fully
  // integrated element stores G int |eps|^2 dV = (2 G / 3) q^T M q, M = [[2,1,1],[1,2,1],
  // [1,1,2]] (the 2x2x2 rule is exact for it), against the lumped rho |q'|^2 / 2. The mode
  // a = -b, c = 0 is M's eigenvector of eigenvalue 1: omega^2 = 4 G / (3 rho). The one-point
  // element without hourglass control does not resist it at all.
  const double G = 1.0;
  const double rho = 1.0e-3;
  const double quarter = 0.5 * std::acos(-1.0) / std::sqrt(4.0 * G / (3.0 * rho));
  const double measured =
      hourglass_quarter_period(ElementFormulation::selective_reduced, G, rho, 2.0 * quarter);
  test::Worst worst("selective hex8 hourglass-mode quarter period vs analytic");
  worst.relative(measured, quarter);
  EXPECT_NEAR(measured, quarter, 1e-4 * quarter);
  EXPECT_LT(hourglass_quarter_period(ElementFormulation::one_point, G, rho, 2.0 * quarter), 0.0);
}

TEST(ExplicitSolver, DilatationalWaveArrivesAtTheMaterialWaveSpeed) {
  // A 1 x 1 x 60 mm bar in uniaxial strain (lateral dofs fixed), linear elastic; the far end
  // feels the pulse after L / c, c = sqrt((K + 4/3 G) / rho).
  const double K = 20.0;
  const double G = 1.0;
  const double rho = 1.0e-3;
  const material::Material law =
      material::LinearViscoelastic({"elastic", "test", rho, K, G, G, 1.0e-3});
  Model m;
  m.mesh = mesh::block_mesh({Vec3::Zero(), Vec3(1, 1, 60), {1, 1, 240}, 0, "bar"});
  m.materials.push_back(law);
  m.fixed = {{"all", {true, true, false}}};
  m.velocities = {{"z_min", 2, Curve({{0.0, 0.01}})}};
  const double c = std::sqrt((K + 4.0 / 3.0 * G) / rho);
  const double length = 50.0;
  m.controls.end_time_ms = 1.3 * length / c;
  m.controls.history_interval_ms = 1.0e-4;
  ExplicitSolver solver(m);
  // First time the node plane at z = 50 mm moves at half the imposed velocity.
  const int probe = 4 * 200; // node (0, 0, k = 200), z = 50 mm
  double arrival = -1.0;
  const RunEnd end = solver.run([&](const HistoryRow& r) {
    if (arrival < 0.0 && solver.velocity_mm_per_ms()[probe](2) >= 0.005) {
      arrival = r.time_ms;
    }
  });
  ASSERT_EQ(end.reason, RunEnd::Reason::end_time) << end.message;
  ASSERT_GT(arrival, 0.0);
  const double measured = length / arrival;
  test::Worst worst("bar wave speed vs sqrt(M / rho)");
  worst.relative(measured, c);
  EXPECT_NEAR(measured, c, 0.02 * c);
}

TEST(ExplicitSolver, EachBlockReportsTheStepItsElementsAllow) {
  // Two unconnected blocks of one linear elastic cube each, edges 1 and 2 mm, at rest: each
  // allows safety h / (sqrt(3) c) (the step length V / sqrt(2 sum |b_a|^2) of a cube is
  // h / sqrt(3); no bulk viscosity at rest), c = sqrt((K + 4/3 G) / rho); the run takes the
  // smaller.
  const double K = 20.0;
  const double G = 1.0;
  const double rho = 1.0e-3;
  Model m;
  m.mesh = mesh::block_mesh({Vec3::Zero(), Vec3(1, 1, 1), {1, 1, 1}, 0, "small"});
  const mesh::Mesh large = mesh::block_mesh({Vec3(5, 0, 0), Vec3(2, 2, 2), {1, 1, 1}, 1, "large"});
  mesh::ElementBlock block = large.blocks.front();
  for (mesh::Hex8& e : block.elements) {
    for (int& n : e) {
      n += m.mesh.node_count();
    }
  }
  m.mesh.coordinates_mm.insert(m.mesh.coordinates_mm.end(), large.coordinates_mm.begin(),
                               large.coordinates_mm.end());
  m.mesh.blocks.push_back(block);
  m.materials.push_back(material::LinearViscoelastic({"elastic", "test", rho, K, G, G, 1.0e-3}));
  m.materials.push_back(m.materials.front());
  m.controls.end_time_ms = 0.01;
  ExplicitSolver solver(m);
  double run_step = 0.0;
  const RunEnd end = solver.run([&](const HistoryRow& r) {
    if (r.cycle == 0) {
      run_step = r.time_step_ms;
    }
  });
  ASSERT_EQ(end.reason, RunEnd::Reason::end_time) << end.message;
  const double c = std::sqrt((K + 4.0 / 3.0 * G) / rho);
  const double safety = m.controls.time_step_safety;
  const std::vector<BlockStep>& first = solver.first_block_steps();
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].block, "small");
  EXPECT_EQ(first[1].block, "large");
  EXPECT_NEAR(first[0].stable_ms, safety * 1.0 / (std::sqrt(3.0) * c), 1e-12 * first[0].stable_ms);
  EXPECT_NEAR(first[1].stable_ms, safety * 2.0 / (std::sqrt(3.0) * c), 1e-12 * first[1].stable_ms);
  EXPECT_EQ(run_step, first[0].stable_ms);
  // At rest to the end: the last cycle's steps are the first's.
  const std::vector<BlockStep> last = solver.block_steps();
  ASSERT_EQ(last.size(), 2u);
  EXPECT_NEAR(last[1].stable_ms, first[1].stable_ms, 1e-12 * first[1].stable_ms);
  // The estimate's one cycle on a copy (the study's configuration lines) says the same.
  const FirstStep estimate = first_step(m);
  EXPECT_EQ(estimate.step_ms, run_step);
  EXPECT_EQ(estimate.setter(), "small");
}

TEST(ExplicitSolver, EnergyBalancesInAStretchedSkinBlock) {
  // A 2 x 2 x 2 block of skin, pulled at 180 /s to about 1.3: kinetic + internal + hourglass +
  // bulk-viscous energy equals the work of the boundary forces.
  Model m;
  m.mesh = mesh::block_mesh({Vec3::Zero(), Vec3(2, 2, 2), {2, 2, 2}, 0, "block"});
  m.materials.push_back(material::builtin("skin-average"));
  m.fixed = {{"x_min", {true, false, false}},
             {"y_min", {false, true, false}},
             {"z_min", {false, false, true}}};
  m.velocities = {{"z_max", 2, Curve({{0.0, 0.36}})}};
  m.controls.end_time_ms = 1.6;
  for (const ElementFormulation formulation :
       {ElementFormulation::one_point, ElementFormulation::selective_reduced}) {
    m.controls.element_formulation = formulation;
    ExplicitSolver solver(m);
    HistoryRow last{};
    const RunEnd end = solver.run([&](const HistoryRow& r) { last = r; });
    ASSERT_EQ(end.reason, RunEnd::Reason::end_time) << end.message;
    EXPECT_GT(last.energy.external_work, 0.0);
    const bool selective = formulation == ElementFormulation::selective_reduced;
    test::Worst worst(selective ? "energy balance error, stretched skin block, selective"
                                : "energy balance error, stretched skin block, one-point");
    worst.add(last.energy.balance_error());
    EXPECT_LT(last.energy.balance_error(), 0.01);
    EXPECT_LT(last.energy.hourglass, 0.1 * last.energy.internal);
    if (selective) {
      EXPECT_EQ(last.energy.hourglass, 0.0);
    }
  }
}

/// History and final fields of an 8 x 8 x 10 skin block (above the solver's threshold for a
/// parallel element loop) pulled at 180 /s on `threads` threads.
std::pair<std::vector<HistoryRow>, std::vector<Vec3>>
run_block(int threads, ElementFormulation formulation = ElementFormulation::one_point) {
  omp_set_num_threads(threads);
  Model m;
  m.mesh = mesh::block_mesh({Vec3::Zero(), Vec3(4, 4, 5), {8, 8, 10}, 0, "block"});
  m.materials.push_back(material::builtin("skin-average"));
  m.fixed = {{"z_min", {true, true, true}}};
  m.velocities = {{"z_max", 2, Curve({{0.0, 0.9}})}};
  m.controls.end_time_ms = 0.2;
  m.controls.element_formulation = formulation;
  ExplicitSolver solver(m);
  std::vector<HistoryRow> rows;
  solver.run([&](const HistoryRow& r) { rows.push_back(r); });
  omp_set_num_threads(1);
  return {rows, solver.displacement_mm()};
}

class ThreadCount : public ::testing::TestWithParam<ElementFormulation> {};

TEST_P(ThreadCount, BitwiseIdenticalOnOneTwoAndThreeThreads) {
  // Three threads split the element loop's 80 batches (or 640 elements) unevenly.
  const auto [rows1, u1] = run_block(1, GetParam());
  for (const int threads : {2, 3}) {
    const auto [rows, u] = run_block(threads, GetParam());
    ASSERT_EQ(rows1.size(), rows.size()) << threads << " threads";
    for (std::size_t i = 0; i < rows1.size(); ++i) {
      EXPECT_EQ(rows1[i].time_ms, rows[i].time_ms);
      EXPECT_EQ(rows1[i].energy.internal, rows[i].energy.internal);
      EXPECT_EQ(rows1[i].energy.kinetic, rows[i].energy.kinetic);
      EXPECT_EQ(rows1[i].reaction_N[0], rows[i].reaction_N[0]);
    }
    for (std::size_t n = 0; n < u1.size(); ++n) {
      EXPECT_EQ(u1[n], u[n]) << threads << " threads, node " << n;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ExplicitSolver, ThreadCount,
                         ::testing::Values(ElementFormulation::one_point,
                                           ElementFormulation::selective_reduced));

/// A 5 x 4 x 3 skin block (60 elements: seven packed batches and four single elements) with
/// its nodes moved at random, pulled along z and sheared along x past the failure stretch.
Model sheared_skin_block(bool packed, HourglassForm form,
                         ElementFormulation formulation = ElementFormulation::one_point,
                         const char* law = "skin-average") {
  Model m;
  m.mesh = mesh::block_mesh({Vec3::Zero(), Vec3(5, 4, 3), {5, 4, 3}, 0, "block"});
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  for (Vec3& x : m.mesh.coordinates_mm) {
    if (x(2) > 0.5 && x(2) < 2.5) {
      x += Vec3(u(rng), u(rng), u(rng));
    }
  }
  m.materials.push_back(material::builtin(law));
  m.fixed = {{"z_min", {true, true, true}}};
  m.velocities = {{"z_max", 2, Curve({{0.0, 1.2}})}, {"z_max", 0, Curve({{0.0, 0.3}})}};
  m.controls.end_time_ms = 1.5;
  m.controls.history_interval_ms = 0.05;
  m.controls.hourglass_form = form;
  m.controls.packed_elements = packed;
  m.controls.element_formulation = formulation;
  return m;
}

TEST(ExplicitSolver, PackedElementsFollowTheElementByElementPath) {
  // The packed batches (element_set_lanes.cpp) against element_force on the same model:
  // histories and fields agree to rounding, erosion included.
  struct Variant {
    HourglassForm form;
    ElementFormulation formulation;
    const char* law;
    const char* name;
  };
  for (const Variant& variant :
       {Variant{HourglassForm::viscous, ElementFormulation::one_point, "skin-average",
                "skin, one-point, viscous"},
        Variant{HourglassForm::stiffness, ElementFormulation::one_point, "skin-average",
                "skin, one-point, stiffness"},
        Variant{HourglassForm::viscous, ElementFormulation::selective_reduced, "skin-average",
                "skin, selective"},
        Variant{HourglassForm::viscous, ElementFormulation::one_point, "muscle",
                "muscle, one-point"},
        Variant{HourglassForm::viscous, ElementFormulation::selective_reduced, "muscle",
                "muscle, selective"}}) {
    const bool skin = std::string(variant.law) == "skin-average";
    const HourglassForm form = variant.form;
    const bool selective = variant.formulation == ElementFormulation::selective_reduced;
    std::vector<std::vector<HistoryRow>> rows(2);
    std::vector<std::vector<Vec3>> u(2);
    std::vector<std::vector<std::uint8_t>> eroded(2);
    std::vector<std::vector<std::vector<double>>> states(2); // [run][element * 8 + point]
    for (int packed = 0; packed < 2; ++packed) {
      ExplicitSolver solver(
          sheared_skin_block(packed == 1, form, variant.formulation, variant.law));
      const RunEnd end = solver.run([&](const HistoryRow& r) { rows[packed].push_back(r); });
      ASSERT_EQ(end.reason, RunEnd::Reason::end_time) << end.message;
      u[packed] = solver.displacement_mm();
      eroded[packed] = solver.eroded();
      for (std::size_t e = 0; e < eroded[packed].size(); ++e) {
        for (int p = 0; p < (selective ? 8 : 1); ++p) {
          states[packed].push_back(solver.point_state(e, p));
        }
      }
      // The packed run does run packed: the seven batches (one-point) or all 60 elements
      // (selective) until the first erosion at least.
      if (packed == 1) {
        EXPECT_GT(solver.packed_element_cycles(), (selective ? 60 : 56) * solver.cycles() / 2);
      } else {
        EXPECT_EQ(solver.packed_element_cycles(), 0);
      }
    }
    test::Worst worst(std::string("packed vs element by element: internal energy, ") +
                      variant.name);
    ASSERT_EQ(rows[0].size(), rows[1].size());
    for (std::size_t i = 0; i < rows[0].size(); ++i) {
      const Energy& a = rows[0][i].energy;
      const Energy& b = rows[1][i].energy;
      const double scale = std::max(a.external_work, 1.0e-9);
      worst.add(std::abs(a.internal - b.internal) / scale);
      EXPECT_NEAR(a.internal, b.internal, 1.0e-8 * scale) << "t = " << rows[0][i].time_ms;
      EXPECT_NEAR(a.hourglass, b.hourglass, 1.0e-8 * scale) << "t = " << rows[0][i].time_ms;
      EXPECT_NEAR(a.bulk_viscous, b.bulk_viscous, 1.0e-8 * scale);
      EXPECT_NEAR(rows[0][i].time_ms, rows[1][i].time_ms, 1.0e-12);
    }
    for (std::size_t n = 0; n < u[0].size(); ++n) {
      EXPECT_LT((u[0][n] - u[1][n]).norm(), 1.0e-9) << "node " << n;
    }
    EXPECT_EQ(eroded[0], eroded[1]);
    // The packed run keeps its states interleaved; each point's state is the same history.
    ASSERT_EQ(states[0].size(), states[1].size());
    for (std::size_t k = 0; k < states[0].size(); ++k) {
      for (std::size_t v = 0; v < states[0][k].size(); ++v) {
        ASSERT_NEAR(states[0][k][v], states[1][k][v],
                    1.0e-9 * std::max(1.0, std::abs(states[0][k][v])))
            << "point " << k << " state " << v;
      }
    }
    if (skin) {
      EXPECT_GT(std::count(eroded[1].begin(), eroded[1].end(), 1), 0) << "the pull should erode";
      EXPECT_GT(rows[1].back().energy.eroded, 0.0);
    }
  }
}

TEST(ExplicitSolver, InvertedGaussPointOfAPackedSelectiveElementIsNamedByThePointPath) {
  // One corner of a selective muscle cube (no erosion) driven through it: the Gauss point by that
  // corner inverts while the element's volume is still positive. The packed element hands it to the
  // point path, which names the element and point as the run without packing does.
  std::vector<std::string> messages;
  for (const bool packed : {false, true}) {
    Model m;
    m.mesh = mesh::block_mesh({Vec3::Zero(), Vec3(1, 1, 1), {1, 1, 1}, 0, "block"});
    mesh::NodeSet corner{"corner", {}};
    mesh::NodeSet others{"others", {}}; // held: only the corner moves
    for (std::size_t n = 0; n < m.mesh.coordinates_mm.size(); ++n) {
      const bool moved = (m.mesh.coordinates_mm[n] - Vec3(1, 1, 1)).norm() < 1e-12;
      (moved ? corner : others).nodes.push_back(static_cast<int>(n));
    }
    ASSERT_EQ(corner.nodes.size(), 1U);
    m.mesh.node_sets.push_back(corner);
    m.mesh.node_sets.push_back(others);
    // The one-term muscle: the built-in's stiffening term would collapse the step first.
    auto muscle = std::get<material::OgdenProny>(material::builtin("muscle")).parameters();
    muscle.ogden.terms.resize(1);
    m.materials.push_back(material::OgdenProny(muscle));
    m.fixed = {{"others", {true, true, true}}};
    m.velocities = {{"corner", 0, Curve({{0.0, 0.0}})},
                    {"corner", 1, Curve({{0.0, 0.0}})},
                    {"corner", 2, Curve({{0.0, -600.0}})}};
    m.controls.end_time_ms = 0.05;
    m.controls.packed_elements = packed;
    m.controls.element_formulation = ElementFormulation::selective_reduced;
    ExplicitSolver solver(m);
    const RunEnd end = solver.run([](const HistoryRow&) {});
    ASSERT_EQ(end.reason, RunEnd::Reason::failed) << end.message;
    EXPECT_NE(end.message.find("inverted at Gauss point"), std::string::npos) << end.message;
    messages.push_back(end.message);
  }
  EXPECT_EQ(messages[0], messages[1]);
}

TEST(ExplicitSolver, InvertedElementInAPackedBatchIsReportedByTheElementPath) {
  // Crushing a skin block: the packed batch hands the inverted element to element_force,
  // which names it as the element-by-element run does.
  // The selective element (its eight points packed) likewise names the element and point.
  for (const ElementFormulation formulation :
       {ElementFormulation::one_point, ElementFormulation::selective_reduced}) {
    std::vector<std::string> messages;
    for (const bool packed : {false, true}) {
      Model m;
      m.mesh = mesh::block_mesh({Vec3::Zero(), Vec3(2, 2, 2), {2, 2, 2}, 0, "block"});
      m.materials.push_back(material::builtin("skin-average"));
      m.fixed = {{"z_min", {true, true, true}}};
      m.velocities = {{"z_max", 2, Curve({{0.0, -300.0}})}};
      m.controls.end_time_ms = 0.05;
      m.controls.time_step_safety = 1.0;
      m.controls.packed_elements = packed;
      m.controls.element_formulation = formulation;
      ExplicitSolver solver(m);
      const RunEnd end = solver.run([](const HistoryRow&) {});
      ASSERT_EQ(end.reason, RunEnd::Reason::failed);
      EXPECT_NE(end.message.find("inverted"), std::string::npos) << end.message;
      EXPECT_NE(end.message.find("hint"), std::string::npos) << end.message;
      messages.push_back(end.message);
    }
    EXPECT_EQ(messages[0], messages[1]);
  }
}

TEST(ExplicitSolver, OnePointElementsOverrideTheBlockFormulation) {
  // A squeezed skin block, selective-reduced: listing every element one-point gives the
  // one-point run to the bit; listing one makes that one (and only it) a one-point element.
  const auto model = [](ElementFormulation formulation, std::vector<std::size_t> one_point) {
    Model m;
    m.mesh = mesh::block_mesh({Vec3::Zero(), Vec3(2, 2, 2), {2, 2, 2}, 0, "block"});
    m.materials.push_back(material::builtin("skin-average"));
    m.fixed = {{"z_min", {true, true, true}}};
    m.velocities = {{"z_max", 2, Curve({{0.0, -20.0}})}};
    m.controls.end_time_ms = 0.01;
    m.controls.element_formulation = formulation;
    m.controls.one_point_elements = std::move(one_point);
    return m;
  };
  const auto final_displacements = [](const Model& m) {
    ExplicitSolver solver(m);
    const RunEnd end = solver.run([](const HistoryRow&) {});
    EXPECT_EQ(end.reason, RunEnd::Reason::end_time) << end.message;
    return solver.displacement_mm();
  };
  const auto one_point = final_displacements(model(ElementFormulation::one_point, {}));
  const auto overridden =
      final_displacements(model(ElementFormulation::selective_reduced, {0, 1, 2, 3, 4, 5, 6, 7}));
  const auto selective = final_displacements(model(ElementFormulation::selective_reduced, {}));
  ASSERT_EQ(one_point.size(), overridden.size());
  double largest_change = 0.0;
  for (std::size_t n = 0; n < one_point.size(); ++n) {
    EXPECT_EQ(one_point[n], overridden[n]) << "node " << n;
    largest_change = std::max(largest_change, (selective[n] - one_point[n]).norm());
  }
  EXPECT_GT(largest_change, 0.0); // the two formulations do differ on this block

  const ExplicitSolver mixed(model(ElementFormulation::selective_reduced, {3}));
  EXPECT_THROW((void)mixed.point_state(3, 1), std::out_of_range); // one point only
  EXPECT_NO_THROW((void)mixed.point_state(2, 7));
  EXPECT_THROW(ExplicitSolver(model(ElementFormulation::selective_reduced, {8})),
               std::invalid_argument); // eight elements: 0-7
}

/// Two identical elastic blocks meeting head-on at +-v are, by symmetry, one block hitting a
/// rigid frictionless plane: modelled so, without hourglass control or bulk viscosity, the
/// total energy stays at its initial kinetic value through impact and rebound. Returns the
/// largest |total - initial| / initial after the rebound (no spring loaded any more).
double colliding_blocks(double penalty_scale, double tolerance, double tolerance_in_contact) {
  const material::Material law =
      material::LinearViscoelastic({"elastic", "test", 1.0e-3, 20.0, 1.0, 1.0, 1.0e-3});
  Model m;
  m.mesh = mesh::block_mesh({Vec3(0, 0, 0.05), Vec3(2, 2, 4), {2, 2, 4}, 0, "block"});
  m.materials.push_back(law);
  m.initial_velocities = {{"all", Vec3(0, 0, -1.0)}};
  RigidBody floor;
  floor.name = "floor";
  floor.shape = Plane{Vec3::Zero(), Vec3(0, 0, 1)};
  m.bodies = {floor};
  Contact touch;
  touch.node_set = "z_min";
  touch.body = 0;
  touch.penalty_scale = penalty_scale;
  m.contacts = {touch};
  m.controls.hourglass_coefficient = 0.0;
  m.controls.bulk_viscosity_linear = 0.0;
  m.controls.bulk_viscosity_quadratic = 0.0;
  m.controls.end_time_ms = 0.6;
  m.controls.history_interval_ms = 0.005;
  ExplicitSolver solver(m);
  const double initial = 0.5 * (2.0 * 2.0 * 4.0 * 1.0e-3) * 1.0;
  double worst_after = 0.0;
  double min_kinetic = initial;
  bool released = false;
  HistoryRow last{};
  const RunEnd end = solver.run([&](const HistoryRow& r) {
    const Energy& e = r.energy;
    const double total = e.kinetic + e.internal + e.contact;
    // Released: the block moves up as a whole and no spring is loaded.
    released = released || (e.contact == 0.0 && solver.velocity_mm_per_ms()[22](2) > 0.5);
    if (released) {
      worst_after = std::max(worst_after, std::abs(total - initial) / initial);
      EXPECT_NEAR(total, initial, tolerance * initial) << "t = " << r.time_ms;
    } else {
      EXPECT_NEAR(total, initial, tolerance_in_contact * initial) << "t = " << r.time_ms;
    }
    min_kinetic = std::min(min_kinetic, e.kinetic);
    last = r;
  });
  EXPECT_EQ(end.reason, RunEnd::Reason::end_time) << end.message;
  EXPECT_LT(min_kinetic, 0.5 * initial); // it did hit the plane
  EXPECT_TRUE(released);                 // and came back
  EXPECT_LT(last.energy.balance_error(), tolerance);
  return worst_after;
}

TEST(ExplicitSolver, ElasticBlocksCollidingConserveEnergy) {
  // The energy a penalty contact gains or loses at the step a node meets the plane grows with
  // the spring (scale s) and the mass of the touching layer (here 1/8 of the block): LS-DYNA's
  // soft scale 0.1 keeps it under 1 %, dermadyn's default 0.5 (stiffer for Hertz contact,
  // tests/contact_test.cpp) near 3 % on this coarse 2 x 2 x 4 mesh.
  test::Worst soft(
      "colliding blocks after rebound, penalty scale 0.1: |total - initial| / initial");
  soft.add(colliding_blocks(0.1, 0.01, 0.06));
  test::Worst stiff(
      "colliding blocks after rebound, penalty scale 0.5: |total - initial| / initial");
  stiff.add(colliding_blocks(Contact{}.penalty_scale, 0.04, 0.08));
}

TEST(ExplicitSolver, PrescribedDisplacementLandsOnItsCurve) {
  Model m = single_element(material::builtin("skin-average"), 180.0, 1.0);
  m.velocities.clear();
  m.displacements = {{"z_max", 2, Curve({{0.0, 0.0}, {0.5, 0.3}, {1.0, 0.1}})}};
  ExplicitSolver solver(m);
  const RunEnd end = solver.run([&](const HistoryRow& r) {
    const double expected = r.time_ms <= 0.5 ? 0.6 * r.time_ms : 0.3 - 0.4 * (r.time_ms - 0.5);
    EXPECT_NEAR(solver.displacement_mm()[7](2), expected, 1e-12) << "t = " << r.time_ms;
  });
  ASSERT_EQ(end.reason, RunEnd::Reason::end_time);
}

TEST(ExplicitSolver, InvertedElementStopsTheRunWithElementTimeAndHint) {
  Model m = single_element(material::builtin("skin-average"), 180.0, 0.01);
  m.velocities = {{"z_max", 2, Curve({{0.0, -300.0}})}}; // 3 mm of travel on a 1 mm cube
  m.controls.time_step_safety = 1.0;
  ExplicitSolver solver(m);
  int rows = 0;
  const RunEnd end = solver.run([&](const HistoryRow&) { ++rows; });
  ASSERT_EQ(end.reason, RunEnd::Reason::failed);
  EXPECT_NE(end.message.find("element 0"), std::string::npos) << end.message;
  EXPECT_NE(end.message.find("ms"), std::string::npos) << end.message;
  EXPECT_NE(end.message.find("hint"), std::string::npos) << end.message;
  EXPECT_GE(rows, 2); // the history up to the failure was delivered
}

TEST(ExplicitSolver, RefusesUnknownNodeSetsAndMaterials) {
  Model m = single_element(material::builtin("skin-average"), 180.0, 1.0);
  m.fixed.push_back({"no_such_set", {true, true, true}});
  EXPECT_THROW(ExplicitSolver{m}, std::out_of_range);
  Model bad = single_element(material::builtin("skin-average"), 180.0, 1.0);
  bad.mesh.blocks[0].material = 3;
  EXPECT_THROW(ExplicitSolver{bad}, std::invalid_argument);
  Model unknown_block = single_element(material::builtin("skin-average"), 180.0, 1.0);
  unknown_block.controls.element_formulation = ElementFormulation::selective_reduced;
  unknown_block.controls.formulation_blocks = {"fat"};
  EXPECT_THROW(ExplicitSolver{unknown_block}, std::invalid_argument);
}

} // namespace
} // namespace dermadyn::solver

namespace dermadyn::solver {
namespace {

/// Axial stress of a single element compressed along z at 180 /s to stretch 0.7, every row.
std::vector<std::pair<double, double>> compressed_element(const Model& model) {
  ExplicitSolver solver(model);
  std::vector<std::pair<double, double>> out;
  (void)solver.run([&](const HistoryRow&) {
    out.emplace_back(1.0 + solver.displacement_mm()[7](2), solver.cauchy_MPa()[0](2, 2));
  });
  return out;
}

TEST(ExplicitSolver, TransverselyIsotropicSkinTakesItsNormalFromTheMesh) {
  const material::Material law = material::builtin("skin-average-ti");
  Model m = single_element(law, 180.0, 0.3 / 0.18);
  m.velocities = {{"z_max", 2, Curve({{0.0, -0.18}})}};
  for (const point::Direction direction :
       {point::Direction::through_thickness, point::Direction::in_plane}) {
    // The layer normal of the block is z; a normal along x makes the same load in-plane.
    m.material_normals = direction == point::Direction::in_plane
                             ? std::vector<tensor::Vec3>{tensor::Vec3(1, 0, 0)}
                             : std::vector<tensor::Vec3>{};
    point::PathOptions path;
    path.stretches = {0.7};
    path.steps = 4000;
    path.direction = direction;
    const point::PointRun reference = point::run(law, path);
    ASSERT_TRUE(reference.error.empty()) << reference.error;
    test::Worst worst(std::string("single -ti element sigma_zz vs point driver, ") +
                      std::string(point::direction_key(direction)));
    for (const auto& [stretch, stress] : compressed_element(m)) {
      if (stretch <= 0.95) {
        const double expected = driver_stress(reference.rows, stretch);
        EXPECT_NEAR(stress, expected, 0.005 * std::abs(expected)) << "stretch " << stretch;
        worst.relative(stress, expected);
      }
    }
  }
}

TEST(ExplicitSolver, RefusesMaterialNormalsThatDoNotFitTheMesh) {
  Model m = single_element(material::builtin("skin-average-ti"), 180.0, 0.1);
  m.material_normals = {tensor::Vec3(0, 0, 1), tensor::Vec3(0, 0, 1)};
  EXPECT_THROW(ExplicitSolver{m}, std::invalid_argument);
  m.material_normals = {tensor::Vec3::Zero()};
  EXPECT_THROW(ExplicitSolver{m}, std::invalid_argument);
  // A law without a normal ignores them.
  m.materials = {material::builtin("skin-average")};
  EXPECT_NO_THROW(ExplicitSolver{m});
}

} // namespace
} // namespace dermadyn::solver
