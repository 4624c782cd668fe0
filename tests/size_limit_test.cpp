// The size guard and the run estimate (issues 29 and 30): a mesh over the memory limit is
// refused before its arrays are allocated, and the estimate counts what the solver will hold.
#include "mesh/block_generator.hpp"
#include "mesh/planform.hpp"
#include "mesh/size_limit.hpp"
#include "solver/run_estimate.hpp"

#include <gtest/gtest.h>
#include <memory>
#include <vector>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

// The sanitizers bring their own allocator, which has no mallopt settings to keep.
#if defined(__SANITIZE_ADDRESS__)
#define DERMADYN_OWN_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DERMADYN_OWN_ALLOCATOR 1
#endif
#endif

namespace dermadyn {
namespace {

/// Sets the process's memory limit for one test and puts the default back after it.
class MemoryLimit : public ::testing::Test {
protected:
  void TearDown() override { mesh::set_memory_limit_bytes(0.75 * mesh::machine_memory_bytes()); }
};

TEST_F(MemoryLimit, DefaultIsThreeQuartersOfTheMachine) {
  EXPECT_GT(mesh::machine_memory_bytes(), 0.0);
  EXPECT_DOUBLE_EQ(mesh::memory_limit_bytes(), 0.75 * mesh::machine_memory_bytes());
}

TEST_F(MemoryLimit, BlockOverTheLimitIsRefusedWithItsCount) {
  mesh::set_memory_limit_bytes(100.0e6); // 100 MB: about 42,000 one-point elements
  mesh::BlockSpec spec;
  spec.divisions = {30, 30, 30}; // 27,000 elements: fits
  EXPECT_EQ(mesh::block_mesh(spec).element_count(), 27000);
  // 2e4^3 = 8e12 elements (15 PB): refused before the arrays exist, so the test cannot run
  // out of memory; the count is a double, so the product does not overflow an int.
  spec.divisions = {20000, 20000, 20000};
  try {
    (void)mesh::block_mesh(spec);
    FAIL() << "a block of 8e12 elements was built";
  } catch (const mesh::TooLarge& e) {
    EXPECT_DOUBLE_EQ(e.elements(), 8.0e12);
    EXPECT_DOUBLE_EQ(e.bytes(), mesh::kBaseBytes + 8.0e12 * mesh::kOnePointElementBytes);
    EXPECT_NE(std::string(e.what()).find("structured grid"), std::string::npos) << e.what();
    EXPECT_NE(e.found().find("8e+12 elements, at least"), std::string::npos) << e.found();
  }
  mesh::set_memory_limit_bytes(0.0); // no limit: a block that would be refused is built
  spec.divisions = {40, 40, 30};
  EXPECT_EQ(mesh::block_mesh(spec).element_count(), 48000);
}

TEST_F(MemoryLimit, PlanformAndExtrusionAreCountedFirst) {
  mesh::set_memory_limit_bytes(100.0e6);
  // A 2,000 mm disc at 0.05 mm: about 1e9 quads in the plane alone.
  EXPECT_THROW((void)mesh::quarter_disc({2000.0, 0.0, 0.05}), mesh::TooLarge);
  // A planform that fits, extruded through 5,000 layers: refused before the nodes exist.
  const mesh::Planform p = mesh::quarter_disc({20.0, 0.0, 1.0});
  ASSERT_LT(p.quads.size() * 10, 40000U);
  EXPECT_THROW((void)mesh::extrude(p, {{"skin", 0, 5000, 0.0, 5.0}}), mesh::TooLarge);
  EXPECT_NO_THROW((void)mesh::extrude(p, {{"skin", 0, 10, 0.0, 5.0}}));
}

TEST(ProcessMemory, FreedModelArraysStayWithTheProcess) {
#if defined(DERMADYN_OWN_ALLOCATOR) || !defined(__GLIBC__)
  GTEST_SKIP() << "not glibc's allocator";
#else
  ASSERT_TRUE(mesh::keep_freed_memory());
  // Three 24 MiB arrays, touched and freed: glibc's defaults would map each on its own and
  // unmap it on free, or trim 72 MiB of free heap top (its trim threshold is at most 64 MiB).
  constexpr std::size_t kBytes = 24u << 20;
  {
    std::vector<std::unique_ptr<std::vector<char>>> arrays;
    for (int i = 0; i < 3; ++i) {
      arrays.push_back(std::make_unique<std::vector<char>>(kBytes, char(1)));
    }
  }
  EXPECT_GE(mallinfo2().fordblks, 3 * kBytes);
#endif
}

TEST(RunEstimate, CountsSelectiveElementsMemoryAndTime) {
  solver::Model m;
  mesh::BlockSpec skin;
  skin.divisions = {10, 10, 2}; // 200 elements
  skin.name = "skin";
  m.mesh = mesh::block_mesh(skin);
  mesh::BlockSpec fat;
  fat.divisions = {10, 10, 3}; // 300 elements
  fat.name = "fat";
  const mesh::Mesh second = mesh::block_mesh(fat);
  const int offset = m.mesh.node_count();
  m.mesh.coordinates_mm.insert(m.mesh.coordinates_mm.end(), second.coordinates_mm.begin(),
                               second.coordinates_mm.end());
  mesh::ElementBlock b = second.blocks.front();
  for (mesh::Hex8& e : b.elements) {
    for (int& n : e) {
      n += offset;
    }
  }
  m.mesh.blocks.push_back(b);
  m.controls.element_formulation = solver::ElementFormulation::selective_reduced;
  m.controls.formulation_blocks = {"skin"};
  m.controls.one_point_elements = {0, 1, 2, 250}; // three in the skin, one in the fat
  const solver::RunEstimate e = solver::estimate_run(m);
  EXPECT_EQ(e.elements, 500.0);
  EXPECT_EQ(e.selective_elements, 197.0);
  EXPECT_EQ(e.nodes, double(m.mesh.node_count()));
  EXPECT_DOUBLE_EQ(e.memory_bytes, mesh::kBaseBytes + 303.0 * mesh::kOnePointElementBytes +
                                       197.0 * mesh::kSelectiveElementBytes);
  const double one =
      303.0 / solver::kOnePointElementCyclesPerS + 197.0 / solver::kSelectiveElementCyclesPerS;
  EXPECT_DOUBLE_EQ(e.seconds_per_cycle(1), one);
  EXPECT_DOUBLE_EQ(e.seconds_per_cycle(2), one / (1.0 + solver::kExtraThreadGain));
  m.controls.element_formulation = solver::ElementFormulation::one_point;
  EXPECT_EQ(solver::estimate_run(m).selective_elements, 0.0);
}

TEST(RunEstimate, ReadableDuration) {
  EXPECT_EQ(solver::readable_duration(0.4171), "0.42 s");
  EXPECT_EQ(solver::readable_duration(42.4), "42 s");
  EXPECT_EQ(solver::readable_duration(600.0), "10 min");
  EXPECT_EQ(solver::readable_duration(8280.0), "2.3 h");
}

} // namespace
} // namespace dermadyn
