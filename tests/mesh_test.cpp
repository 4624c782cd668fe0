// Mesh data and the block generator.
#include "mesh/block_generator.hpp"

#include <gtest/gtest.h>

namespace dermadyn::mesh {
namespace {

TEST(BlockMesh, NodesElementsAndFaceSets) {
  const Mesh m = block_mesh({tensor::Vec3(1, 2, 3), tensor::Vec3(2, 4, 6), {2, 3, 4}, 5, "b"});
  EXPECT_EQ(m.node_count(), 3 * 4 * 5);
  EXPECT_EQ(m.element_count(), 2 * 3 * 4);
  EXPECT_EQ(m.blocks[0].material, 5);
  EXPECT_EQ(m.node_set("x_min").nodes.size(), 4u * 5u);
  EXPECT_EQ(m.node_set("z_max").nodes.size(), 3u * 4u);
  EXPECT_EQ(m.node_set("all").nodes.size(), 60u);
  for (const int n : m.node_set("y_max").nodes) {
    EXPECT_DOUBLE_EQ(m.coordinates_mm[static_cast<std::size_t>(n)](1), 6.0);
  }
  EXPECT_NO_THROW(m.validate());
  EXPECT_THROW((void)m.node_set("top"), std::out_of_range);
}

TEST(BlockMesh, RefusesBadSpecsAndValidateFindsBadElements) {
  EXPECT_THROW((void)block_mesh({tensor::Vec3::Zero(), tensor::Vec3(1, -1, 1), {1, 1, 1}, 0, "b"}),
               std::invalid_argument);
  EXPECT_THROW((void)block_mesh({tensor::Vec3::Zero(), tensor::Vec3::Ones(), {1, 0, 1}, 0, "b"}),
               std::invalid_argument);
  Mesh m = block_mesh({});
  for (std::size_t a = 0; a < 4; ++a) { // top and bottom faces swapped: mirrored, inverted
    std::swap(m.blocks[0].elements[0][a], m.blocks[0].elements[0][a + 4]);
  }
  EXPECT_THROW(m.validate(), std::invalid_argument);
  m = block_mesh({});
  m.blocks[0].elements[0][1] = 0; // repeated node
  EXPECT_THROW(m.validate(), std::invalid_argument);
  m = block_mesh({});
  m.blocks[0].elements[0][1] = 99; // out of range
  EXPECT_THROW(m.validate(), std::invalid_argument);
}

} // namespace
} // namespace dermadyn::mesh
