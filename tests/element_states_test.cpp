// The element loop's state layout (solver/element_states.hpp): which elements go in packed
// batches, every interleaved group on its own cache line, no two states sharing a double, and
// the copies flipping per work item.
#include "solver/element_states.hpp"

#include "material/law_lanes.hpp"
#include "tensor/lanes.hpp"

#include <cstdint>
#include <gtest/gtest.h>
#include <set>
#include <vector>

namespace dermadyn::solver {
namespace {

using tensor::kLanes;

/// Own one-point elements of odd sizes between the interleaved groups, so that only the
/// rounding of the groups' offsets can put them on a line: 3 own (5 doubles), a batch of 8
/// (7 doubles), 1 own (3), a selective element with a packed law (7 per point), one without
/// (3 per point), 2 one-point with a packed law of another block (too few for a batch).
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
  out.push_back({7, 1, 2, true});
  out.push_back({7, 1, 2, true});
  return out;
}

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
  EXPECT_EQ(s.storage(3), ElementStates::Storage::batch_lane);
  EXPECT_EQ(s.storage(12), ElementStates::Storage::point_lanes);
  EXPECT_EQ(s.storage(13), ElementStates::Storage::own);
  EXPECT_EQ(s.storage(14), ElementStates::Storage::own);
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
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(s.start_of(e)) % 64, 0U) << "element " << e;
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(s.step_of(e)) % 64, 0U) << "element " << e;
  }
}

/// A value unique to element e, point p, entry v.
double tag(std::size_t e, int p, std::size_t v) {
  return 1000.0 * static_cast<double>(e) + 10.0 * (p + 1) + static_cast<double>(v);
}

TEST(ElementStates, EveryPointKeepsItsOwnDoublesAndTheCopiesFlipPerItem) {
  const std::vector<ElementStates::Element> elements = mixed_layout();
  ElementStates s(elements, true);
  const auto points = [&](std::size_t e) { return elements[e].points == 1 ? 1 : 8; };
  const auto point_index = [&](std::size_t e, int p) { return elements[e].points == 1 ? -1 : p; };
  for (std::size_t e = 0; e < elements.size(); ++e) {
    for (int p = 0; p < points(e); ++p) {
      std::vector<double> in(elements[e].state_size);
      for (std::size_t v = 0; v < in.size(); ++v) {
        in[v] = tag(e, p, v);
      }
      s.initialise(e, point_index(e, p), in);
    }
  }
  // A step writes the negated state into the other copy of the batch's elements only (work
  // item 3); after advance(3) the batch starts from it, every other element from its own.
  const std::size_t batch_item = 3;
  ASSERT_TRUE(s.work()[batch_item].packed);
  for (std::size_t l = 0; l < kLanes; ++l) {
    const std::size_t e = 3 + l;
    std::vector<double> out(elements[e].state_size);
    for (std::size_t v = 0; v < out.size(); ++v) {
      out[v] = -tag(e, 0, v);
    }
    s.set(s.step_of(e), e, -1, out);
  }
  s.advance(batch_item);
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const bool stepped = s.storage(e) == ElementStates::Storage::batch_lane;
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

} // namespace
} // namespace dermadyn::solver
