// Element-cycles per second of the explicit solver on a >= 50 000-element block of the skin
// law pulled at one end (issue 3 target: >= 2.5 M element-cycles/s per thread on the 2-core dev
// machine, and >= 1.8x on 2 threads). Arguments: block size n (n x n x 32 elements), cycles,
// threads, packed (1: the one-point skin elements in packed batches, the default; 0: element by
// element, the reference path), selective (1: the selectively reduced element, whose eight
// points run packed). Paired runs of the two paths in one process are the fair
// comparison on a shared machine.
//
//   build/release/bench/dermadyn_bench_solver

#include "mesh/block_generator.hpp"
#include "solver/explicit_solver.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

namespace {

using namespace dermadyn;

void BM_SolverElementCycles(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  solver::Model m;
  m.mesh = mesh::block_mesh({tensor::Vec3::Zero(), tensor::Vec3(n, n, 32), {n, n, 32}, 0, "b"});
  m.materials.push_back(material::builtin("skin-average"));
  m.fixed = {{"z_min", {true, true, true}}};
  m.velocities = {{"z_max", 2, solver::Curve({{0.0, 1.0}})}};
  m.controls.end_time_ms = 1.0e6;
  m.controls.end_cycle = static_cast<int>(state.range(1));
  m.controls.history_interval_ms = 1.0e6;
  m.controls.packed_elements = state.range(3) != 0;
  if (state.range(4) != 0) {
    m.controls.element_formulation = solver::ElementFormulation::selective_reduced;
  }
  omp_set_num_threads(static_cast<int>(state.range(2)));
  const double elements = m.mesh.element_count();
  double element_cycles = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    solver::ExplicitSolver s(m);
    state.ResumeTiming();
    s.run([](const solver::HistoryRow&) {});
    element_cycles += elements * static_cast<double>(s.cycles() + 1); // + the t = 0 forces
  }
  omp_set_num_threads(1);
  state.counters["elements"] = elements;
  state.counters["element_cycles_per_s"] =
      benchmark::Counter(element_cycles, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SolverElementCycles)
    ->ArgNames({"n", "cycles", "threads", "packed", "selective"})
    ->Args({40, 100, 1, 1, 0})
    ->Args({40, 100, 1, 0, 0})
    ->Args({40, 100, 2, 1, 0})
    ->Args({40, 100, 2, 0, 0})
    ->Args({40, 20, 1, 1, 1})
    ->Args({40, 20, 1, 0, 1})
    ->Args({10, 320, 1, 1, 1}) // 3,200 elements: states of 16 MB instead of 262 MB
    ->Args({5, 1280, 1, 1, 1}) // 800 elements: 4 MB, within the caches
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

} // namespace

BENCHMARK_MAIN();
