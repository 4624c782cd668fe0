// Speed of the skin law: one point update and a structure-of-arrays block update of
// QlvOgdenDamage with 2 Ogden terms (skin-average-c), 5 Prony terms and damage on.
// Target (issue 2): <= 250 ns per point update on one core of the 2-core dev machine.
//
//   build/release/bench/dermadyn_bench --benchmark_filter=Qlv

#include "material/law_lanes.hpp"
#include "material/material.hpp"

#include <benchmark/benchmark.h>
#include <memory>
#include <random>
#include <span>

namespace {

using dermadyn::material::QlvOgdenDamage;
using dermadyn::tensor::Mat3;

/// Deformation gradients of a loaded skin point: stretch to ~1.5 with shear and rotation.
std::vector<Mat3> deformations(std::size_t n) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<Mat3> f(n);
  for (Mat3& F : f) {
    F = Mat3::Identity();
    F(0, 0) = 1.3 + 2.0 * u(rng);
    F(1, 1) = 0.9 + u(rng);
    F(2, 2) = 0.95 + u(rng);
    F(0, 1) = u(rng);
    F(1, 2) = u(rng);
    F(2, 0) = u(rng);
  }
  return f;
}

void BM_QlvOgdenDamagePointUpdate(benchmark::State& state) {
  const dermadyn::material::Material m = dermadyn::material::builtin("skin-average-c");
  const auto& law = std::get<QlvOgdenDamage>(m);
  const std::vector<Mat3> f = deformations(64);
  std::vector<double> a = law.state_layout().initial_state();
  std::vector<double> b = a;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto r = law.update(f[i % f.size()], 1.0e-4, a, b);
    benchmark::DoNotOptimize(r);
    a.swap(b);
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_QlvOgdenDamagePointUpdate);

/// The same update with the Prony factors of dt computed once, as the solver does per cycle.
void BM_QlvOgdenDamagePointUpdateSharedDt(benchmark::State& state) {
  const dermadyn::material::Material m = dermadyn::material::builtin("skin-average-c");
  const auto& law = std::get<QlvOgdenDamage>(m);
  const std::vector<Mat3> f = deformations(64);
  const auto factors = law.core().prony().all_factors(1.0e-4);
  std::vector<double> a = law.state_layout().initial_state();
  std::vector<double> b = a;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto r = law.update(f[i % f.size()], factors, a, b);
    benchmark::DoNotOptimize(r);
    a.swap(b);
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_QlvOgdenDamagePointUpdateSharedDt);

/// The eigen-decomposition of C alone.
void BM_EigenSymmetric(benchmark::State& state) {
  const std::vector<Mat3> f = deformations(64);
  std::size_t i = 0;
  for (auto _ : state) {
    const Mat3& F = f[i++ % f.size()];
    benchmark::DoNotOptimize(dermadyn::tensor::eigen_symmetric(F.transpose() * F));
  }
}
BENCHMARK(BM_EigenSymmetric);

/// The packed Jacobi eigen-decomposition of C over 512 batches of kLanes points, `group`
/// batches per call (tensor::eigen_symmetric_groups; 1: eigen_symmetric_lanes' chains one
/// after the other). Items: points.
void BM_JacobiLaneGroups(benchmark::State& state) {
  using dermadyn::tensor::kLanes;
  const std::size_t batches = 512;
  const std::vector<Mat3> f = deformations(batches * kLanes);
  std::vector<dermadyn::tensor::LaneSymmetric> c(batches);
  for (std::size_t p = 0; p < f.size(); ++p) {
    const Mat3 C = f[p].transpose() * f[p];
    const std::array<double, 6> voigt{C(0, 0), C(1, 1), C(2, 2), C(1, 2), C(0, 2), C(0, 1)};
    for (std::size_t k = 0; k < 6; ++k) {
      c[p / kLanes][k][p % kLanes] = voigt[k];
    }
  }
  const auto group = static_cast<std::size_t>(state.range(0));
  std::vector<std::array<dermadyn::tensor::Lanes, 3>> values(group);
  std::vector<dermadyn::tensor::LaneMatrix> vectors(group);
  std::unique_ptr<bool[]> converged(new bool[group]);
  for (auto _ : state) {
    for (std::size_t b = 0; b + group <= batches; b += group) {
      dermadyn::tensor::eigen_symmetric_groups(std::span(c).subspan(b, group), values, vectors,
                                               std::span(converged.get(), group));
      benchmark::DoNotOptimize(values[0][0][0]);
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * batches * kLanes));
}
BENCHMARK(BM_JacobiLaneGroups)->Arg(1)->Arg(2)->Arg(4);

/// The packed law (law_lanes.hpp): 8 points per call, as the solver's batches, for the set
/// `name` (the transversely isotropic skin with its normal along z, the default).
void BM_QlvOgdenDamageLaneUpdate(benchmark::State& state, const char* name) {
  const dermadyn::material::Material m = dermadyn::material::builtin(name);
  const auto& law = std::get<QlvOgdenDamage>(m);
  constexpr std::size_t kLanes = dermadyn::tensor::kLanes;
  const std::size_t size = law.state_layout().size();
  const auto points = static_cast<std::size_t>(state.range(0));
  std::vector<double> old_state(points * size);
  for (std::size_t p = 0; p < points; ++p) { // groups of kLanes interleaved states
    dermadyn::material::lane_state_set(old_state.data() + p / kLanes * kLanes * size, p % kLanes,
                                       law.state_layout().initial_state());
  }
  std::vector<double> new_state(old_state.size());
  const std::vector<Mat3> f = deformations(points);
  std::vector<dermadyn::tensor::LaneMatrix> F(points / kLanes);
  for (std::size_t p = 0; p < points; ++p) {
    for (std::size_t k = 0; k < 9; ++k) {
      F[p / kLanes][k][p % kLanes] = f[p](static_cast<int>(k / 3), static_cast<int>(k % 3));
    }
  }
  const dermadyn::material::StepFactors factors = dermadyn::material::step_factors(m, 1.0e-4);
  dermadyn::material::LaneResponse r;
  for (auto _ : state) {
    for (std::size_t batch = 0; batch < F.size(); ++batch) {
      const bool ok = dermadyn::material::update_lanes(m, factors.prony, F[batch],
                                                       old_state.data() + batch * kLanes * size,
                                                       new_state.data() + batch * kLanes * size, r);
      benchmark::DoNotOptimize(ok);
      benchmark::DoNotOptimize(r.cauchy_MPa[0][0]);
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points));
}
BENCHMARK_CAPTURE(BM_QlvOgdenDamageLaneUpdate, skin_average_c, "skin-average-c")
    ->Arg(1024)
    ->Arg(16384);
BENCHMARK_CAPTURE(BM_QlvOgdenDamageLaneUpdate, skin_average, "skin-average")->Arg(16384);
BENCHMARK_CAPTURE(BM_QlvOgdenDamageLaneUpdate, skin_average_ti, "skin-average-ti")->Arg(16384);

} // namespace

BENCHMARK_MAIN();
