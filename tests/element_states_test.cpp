// The element loop's state layout (solver/element_states.hpp): which elements go in packed
// batches, every interleaved group on its own cache line, no two states sharing a double, and
// the copies flipping per work item.
#include "solver/element_states.hpp"
#include "tensor/cache_aligned.hpp"
#include "tensor/lanes.hpp"

#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

namespace dermadyn::solver {
namespace {

using tensor::kLanes;

/// Own one-point elements of odd sizes between the interleaved groups, so that only the
/// rounding of the groups' offsets can put them on a line:
/// - 0-2: own, 5 doubles (no packed law);
/// - 3-10: a batch of 8 of block 1, 7 doubles (work item 3);
/// - 11: own, 3 doubles;
/// - 12: a selective element with a packed law, 7 doubles a point;
/// - 13: a selective element without one, 3 doubles a point;
/// - 14-21: eight one-point elements with a packed law, four of block 2 then four of block 3:
///   enough for a batch, but not of one block, so each is its own work item.
std::vector<ElementStates::Element> mixed_layout() {
  std::vector<ElementStates::Element> out;
  for (int i = 0; i < 3; ++i) {
    out.push_back({5, 1, 0, false});
  }
  for (std::size_t l = 0; l < kLanes; ++l) {
    out.push_back({7, 1, 1, true});
  }
  out.push_back({3, 1, 0, false});
  out.push_back({7, 8, 1, true});
  out.push_back({3, 8, 0, false});
  for (std::size_t l = 0; l < kLanes; ++l) {
    out.push_back({7, 1, l < kLanes / 2 ? 2 : 3, true});
  }
  return out;
}

constexpr std::size_t kBatchItem = 3;

TEST(ElementStates, PacksOnlyFullBatchesOfOneBlock) {
  const std::vector<ElementStates::Element> elements = mixed_layout();
  const ElementStates s(elements, true);
  std::vector<std::size_t> packed;
  for (const ElementStates::WorkItem& item : s.work()) {
    if (item.packed) {
      packed.push_back(item.first);
    }
  }
  EXPECT_EQ(packed, std::vector<std::size_t>{3});
  EXPECT_EQ(s.work().size(), elements.size() - kLanes + 1);
  EXPECT_EQ(s.work()[kBatchItem].first, 3U);
  EXPECT_EQ(s.storage(3), ElementStates::Storage::batch_lane);
  EXPECT_EQ(s.storage(12), ElementStates::Storage::point_lanes);
  EXPECT_EQ(s.storage(13), ElementStates::Storage::own);
  for (std::size_t e = 14; e < elements.size(); ++e) {
    EXPECT_EQ(s.storage(e), ElementStates::Storage::own) << "element " << e;
  }
  const ElementStates by_element(elements, false);
  for (const ElementStates::WorkItem& item : by_element.work()) {
    EXPECT_FALSE(item.packed);
  }
}

TEST(ElementStates, InterleavedGroupsStartACacheLineInBothCopies) {
  const std::vector<ElementStates::Element> elements = mixed_layout();
  ElementStates s(elements, true);
  for (std::size_t e = 0; e < elements.size(); ++e) {
    if (s.storage(e) == ElementStates::Storage::own) {
      continue;
    }
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(s.start_of(e)) % tensor::kCacheLineBytes, 0U)
        << "element " << e;
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(s.step_of(e)) % tensor::kCacheLineBytes, 0U)
        << "element " << e;
  }
}

/// A value unique to element e, point p, entry v.
double tag(std::size_t e, int p, std::size_t v) {
  return 1000.0 * static_cast<double>(e) + 10.0 * (p + 1) + static_cast<double>(v);
}

/// Every point of every element initialised to its tags, a step written into the other copy
/// of every element (the tags negated), then only the batch's item advanced: the batch starts
/// from its step, every other element still from its own start.
void check_flip(bool packed) {
  const std::vector<ElementStates::Element> elements = mixed_layout();
  ElementStates s(elements, packed);
  const auto points = [&](std::size_t e) { return elements[e].points; };
  const auto point_index = [&](std::size_t e, int p) { return elements[e].points == 1 ? -1 : p; };
  for (std::size_t e = 0; e < elements.size(); ++e) {
    for (int p = 0; p < points(e); ++p) {
      std::vector<double> in(elements[e].state_size);
      for (std::size_t v = 0; v < in.size(); ++v) {
        in[v] = tag(e, p, v);
      }
      s.initialise(e, point_index(e, p), in);
      for (double& x : in) {
        x = -x;
      }
      s.set(s.step_of(e), e, point_index(e, p), in);
    }
  }
  const ElementStates::WorkItem item = s.work()[kBatchItem];
  const std::size_t stepped_end = item.first + (item.packed ? kLanes : 1);
  s.advance(kBatchItem);
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const bool stepped = e >= item.first && e < stepped_end;
    for (int p = 0; p < points(e); ++p) {
      std::vector<double> got(elements[e].state_size);
      s.get(s.start_of(e), e, point_index(e, p), got);
      for (std::size_t v = 0; v < got.size(); ++v) {
        ASSERT_EQ(got[v], stepped ? -tag(e, p, v) : tag(e, p, v))
            << "element " << e << " point " << p << " entry " << v;
      }
    }
  }
}

TEST(ElementStates, EveryPointKeepsItsOwnDoublesAndTheCopiesFlipPerItem) {
  check_flip(true);
}

TEST(ElementStates, ElementByElementKeepsItsOwnDoublesAndFlipsPerElement) {
  check_flip(false);
}

} // namespace
} // namespace dermadyn::solver
