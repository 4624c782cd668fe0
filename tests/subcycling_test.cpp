// Time-step subcycling (solver/subcycling.hpp): a bar of a stiff and a soft material, whose
// soft part steps four times the stiff part's step, against the single step and the analytic
// wave; a bar whose elements all allow one step, where subcycling changes no bit; the thread
// count; the control's bad values.
#include "mesh/block_generator.hpp"
#include "solver/explicit_solver.hpp"
#include "test_support.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <omp.h>

namespace dermadyn::solver {
namespace {

using tensor::Vec3;

constexpr double kRho = 1.0e-3;
constexpr double kStiffK = 500.0; ///< with G 25: 5 times the soft wave speed
constexpr double kStiffG = 25.0;
constexpr double kSoftK = 20.0;
constexpr double kSoftG = 1.0;

double wave_speed(double K, double G) {
  return std::sqrt((K + 4.0 / 3.0 * G) / kRho);
}

/// A bar of `width` x `width` x 40 mm in uniaxial strain (lateral dofs held), 0.25 mm elements,
/// its first `stiff_mm` stiff (block "stiff") and the rest soft ("soft"), its end z = 0 driven
/// at 0.01 mm/ms.
Model two_material_bar(int width, double stiff_mm, int subcycle_max) {
  Model m;
  const int along = 160;
  m.mesh = mesh::block_mesh(
      {Vec3::Zero(), Vec3(0.25 * width, 0.25 * width, 40.0), {width, width, along}, 0, "soft"});
  mesh::ElementBlock all = m.mesh.blocks.front();
  mesh::ElementBlock stiff{"stiff", 0, {}};
  mesh::ElementBlock soft{"soft", stiff_mm > 0.0 ? 1 : 0, {}};
  for (const mesh::Hex8& e : all.elements) {
    double z = 0.0;
    for (const int n : e) {
      z += 0.125 * m.mesh.coordinates_mm[static_cast<std::size_t>(n)](2);
    }
    (z < stiff_mm ? stiff : soft).elements.push_back(e);
  }
  m.mesh.blocks = {soft};
  if (!stiff.elements.empty()) {
    m.mesh.blocks.insert(m.mesh.blocks.begin(), stiff);
  }
  if (stiff_mm > 0.0) {
    m.materials.push_back(
        material::LinearViscoelastic({"stiff", "test", kRho, kStiffK, kStiffG, kStiffG, 1.0e-3}));
  }
  m.materials.push_back(
      material::LinearViscoelastic({"soft", "test", kRho, kSoftK, kSoftG, kSoftG, 1.0e-3}));
  m.fixed = {{"all", {true, true, false}}};
  m.velocities = {{"z_min", 2, Curve({{0.0, 0.01}})}};
  m.controls.end_time_ms = 0.2;
  m.controls.history_interval_ms = 2.0e-3;
  m.controls.subcycle_max = subcycle_max;
  return m;
}

/// What a bar run gives: the probe node's z velocity per history row, when it first reached
/// `threshold`, the worst energy balance, and the element updates against a single step's.
struct BarRun {
  std::vector<double> times;
  std::vector<double> probe_velocity;
  double arrival = -1.0;
  double worst_balance = 0.0;
  long updates = 0;
  long single_step_updates = 0;
  std::vector<HistoryRow> rows;
};

BarRun run_bar(const Model& m, int probe, double threshold) {
  ExplicitSolver solver(m);
  BarRun out;
  const RunEnd end = solver.run([&](const HistoryRow& r) {
    const double v = solver.velocity_mm_per_ms()[static_cast<std::size_t>(probe)](2);
    out.times.push_back(r.time_ms);
    out.probe_velocity.push_back(v);
    if (out.arrival < 0.0 && v >= threshold) {
      out.arrival = r.time_ms;
    }
    if (r.time_ms >= 0.05) { // past the first rows, whose energies are a few steps' work
      out.worst_balance = std::max(out.worst_balance, r.energy.balance_error());
    }
    out.rows.push_back(r);
  });
  EXPECT_EQ(end.reason, RunEnd::Reason::end_time) << end.message;
  out.updates = solver.element_updates();
  out.single_step_updates = static_cast<long>(m.mesh.element_count()) * (solver.cycles() + 1);
  return out;
}

TEST(Subcycling, TwoMaterialBarKeepsItsWaveItsReflectionAndItsEnergy) {
  // The pulse crosses 10 mm of stiff material, then the soft: it reaches z = 30 mm after
  // 10 / c_stiff + 20 / c_soft, with the transmitted velocity 2 Z_s / (Z_s + Z_soft) of the
  // driven one (Z = rho c). The soft elements allow 5 times the stiff ones' step, so they and
  // their nodes take 4; the interface elements and the stiff part step h.
  const double c_stiff = wave_speed(kStiffK, kStiffG);
  const double c_soft = wave_speed(kSoftK, kSoftG);
  const double transmitted = 2.0 * c_stiff / (c_stiff + c_soft) * 0.01;
  const int probe = 4 * 120; // node (0, 0, k = 120): z = 30 mm
  const BarRun single = run_bar(two_material_bar(1, 10.0, 1), probe, 0.5 * transmitted);
  const BarRun sub = run_bar(two_material_bar(1, 10.0, 4), probe, 0.5 * transmitted);
  const double analytic = 10.0 / c_stiff + 20.0 / c_soft;
  ASSERT_GT(single.arrival, 0.0);
  ASSERT_GT(sub.arrival, 0.0);
  test::Worst arrival("subcycled bar: wave arrival vs 10/c_stiff + 20/c_soft");
  arrival.relative(sub.arrival, analytic);
  EXPECT_NEAR(sub.arrival, analytic, 0.03 * analytic);
  EXPECT_NEAR(sub.arrival, single.arrival, 0.01 * analytic);
  // The transmitted velocity behind the front, before the wave the interface reflected comes
  // back from the driven end (2 x 10 mm / c_stiff later): the analytic one, and the single
  // step's. Then the single step's through every row.
  const auto at = [](const BarRun& r, double t) {
    std::size_t i = 0;
    while (i + 1 < r.times.size() && r.times[i] < t) {
      ++i;
    }
    return r.probe_velocity[i];
  };
  const double plateau = analytic + 10.0 / c_stiff;
  test::Worst amplitude("subcycled bar: transmitted velocity vs 2 Z_s / (Z_s + Z_soft) v");
  amplitude.relative(at(sub, plateau), transmitted);
  EXPECT_NEAR(at(sub, plateau), transmitted, 0.05 * transmitted);
  double worst = 0.0;
  for (double t = 0.0; t < 0.2; t += 0.002) {
    worst = std::max(worst, std::abs(at(sub, t) - at(single, t)));
  }
  test::Worst history("subcycled bar: probe velocity vs the single step's, largest difference");
  history.relative(worst + transmitted, transmitted);
  EXPECT_LT(worst, 0.1 * transmitted);
  // Energy balance: every row's past the first (both within a few 1e-3, as the driven end's
  // wave rings), the last row's, and the element updates saved.
  EXPECT_LT(single.worst_balance, 5e-3);
  EXPECT_LT(sub.worst_balance, 5e-3);
  EXPECT_LT(sub.rows.back().energy.balance_error(), 1e-4);
  EXPECT_EQ(single.updates, single.single_step_updates);
  EXPECT_LT(sub.updates, 0.5 * sub.single_step_updates);
  // The driven end's work, and the energy stored, within 1 % of the single step's.
  const Energy& a = single.rows.back().energy;
  const Energy& b = sub.rows.back().energy;
  EXPECT_NEAR(b.external_work, a.external_work, 0.01 * a.external_work);
  EXPECT_NEAR(b.internal, a.internal, 0.01 * a.internal);
  EXPECT_NEAR(b.kinetic, a.kinetic, 0.01 * a.kinetic);
}

TEST(Subcycling, KeepsTheStatesOfTheElementsBetweenTheirUpdates) {
  // A viscoelastic soft part (short-time shear modulus twice the long-time one, decay 50 /ms),
  // last in element order: its elements update every fourth slot and must find their own
  // state at each update, the last ones of the element loop included. Their stresses at the
  // end agree with the single step's.
  const auto viscous = [](Model m) {
    m.materials.back() =
        material::LinearViscoelastic({"soft", "test", kRho, kSoftK, 2.0 * kSoftG, kSoftG, 50.0});
    return m;
  };
  const Model single_model = viscous(two_material_bar(1, 10.0, 1));
  const Model sub_model = viscous(two_material_bar(1, 10.0, 4));
  ExplicitSolver single(single_model);
  ExplicitSolver sub(sub_model);
  ASSERT_EQ(single.run([](const HistoryRow&) {}).reason, RunEnd::Reason::end_time);
  ASSERT_EQ(sub.run([](const HistoryRow&) {}).reason, RunEnd::Reason::end_time);
  EXPECT_LT(sub.element_updates(), single.element_updates() / 2);
  // Where the wave has passed (z 10-25 mm): the axial stress, element by element.
  const double scale = std::abs(single.cauchy_MPa()[60](2, 2));
  ASSERT_GT(scale, 0.0);
  double worst = 0.0;
  for (std::size_t e = 40; e < 100; ++e) {
    worst = std::max(worst, std::abs(sub.cauchy_MPa()[e](2, 2) - single.cauchy_MPa()[e](2, 2)));
  }
  test::Worst stress("subcycled viscoelastic bar: axial stress vs the single step's");
  stress.relative(worst + scale, scale);
  EXPECT_LT(worst, 0.05 * scale);
}

TEST(Subcycling, ChangesNoBitWhereEveryElementAllowsTheSameStep) {
  // One material: every element allows the run's step and no more, so every node and element
  // steps h and the run is the plain central difference, bit for bit.
  Model plain = two_material_bar(1, 0.0, 1);
  Model sub = plain;
  sub.controls.subcycle_max = 4;
  const BarRun a = run_bar(plain, 4 * 120, 1e30);
  const BarRun b = run_bar(sub, 4 * 120, 1e30);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].time_ms, b.rows[i].time_ms);
    EXPECT_EQ(a.rows[i].energy.kinetic, b.rows[i].energy.kinetic);
    EXPECT_EQ(a.rows[i].energy.internal, b.rows[i].energy.internal);
    EXPECT_EQ(a.probe_velocity[i], b.probe_velocity[i]);
  }
  EXPECT_EQ(b.updates, b.single_step_updates);
}

TEST(Subcycling, GivesTheSameBitsOnAnyNumberOfThreads) {
  // A 2 x 2 bar (640 elements: the element loop runs in parallel); the work split of each
  // phase follows the items it updates, and each element's arithmetic is the same.
  const Model m = two_material_bar(2, 10.0, 4);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const BarRun one = run_bar(m, 9 * 120, 1e30);
  omp_set_num_threads(3);
  const BarRun three = run_bar(m, 9 * 120, 1e30);
  omp_set_num_threads(threads);
  ASSERT_EQ(one.rows.size(), three.rows.size());
  for (std::size_t i = 0; i < one.rows.size(); ++i) {
    EXPECT_EQ(one.rows[i].energy.internal, three.rows[i].energy.internal);
    EXPECT_EQ(one.rows[i].energy.hourglass, three.rows[i].energy.hourglass);
    EXPECT_EQ(one.probe_velocity[i], three.probe_velocity[i]);
  }
  EXPECT_LT(one.updates, one.single_step_updates);
}

TEST(Subcycling, RefusesAMultipleThatIsNotOneTwoOrFour) {
  for (const int bad : {0, 3, 8}) {
    Model m = two_material_bar(1, 10.0, bad);
    try {
      ExplicitSolver solver(m);
      ADD_FAILURE() << "subcycle_max " << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("subcycle_max: expected 1 (off), 2 or 4"),
                std::string::npos)
          << e.what();
    }
  }
}

} // namespace
} // namespace dermadyn::solver
