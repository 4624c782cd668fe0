// Mesh data, the block generator and the quarter-disc planform with its extrusion.
#include "mesh/block_generator.hpp"
#include "mesh/layered_cylinder.hpp"
#include "mesh/planform.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <numbers>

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

namespace dermadyn::mesh {
namespace {

double planform_area(const Planform& p) {
  double area = 0.0;
  for (const auto& q : p.quads) {
    for (std::size_t a = 0; a < 4; ++a) {
      const tensor::Vec2& u = p.points_mm[static_cast<std::size_t>(q[a])];
      const tensor::Vec2& v = p.points_mm[static_cast<std::size_t>(q[(a + 1) % 4])];
      area += 0.5 * (u(0) * v(1) - u(1) * v(0)); // shoelace: positive when counter-clockwise
    }
  }
  return area;
}

TEST(Planform, QuarterDiscFollowsItsCircleAndTilesTheArea) {
  const Planform disc = quarter_disc({25.4, 0.0, 2.0});
  for (const int id : disc.circle) {
    EXPECT_NEAR(disc.points_mm[static_cast<std::size_t>(id)].norm(), 25.4, 1e-12);
  }
  // Chords under-fill the arc by (1 - sin(t)/t) for the 20 cells' angle t = pi / 40.
  const double t = std::numbers::pi / 40.0;
  EXPECT_NEAR(planform_area(disc), std::numbers::pi * 25.4 * 25.4 / 4.0 * std::sin(t) / t, 1e-9);
  for (const auto& q : disc.quads) { // every quad counter-clockwise and not degenerate
    Planform one{disc.points_mm, {q}, {}, {}};
    EXPECT_GT(planform_area(one), 0.3);
  }
  const Planform plate = quarter_disc({25.4, 63.5, 2.0});
  EXPECT_NEAR(planform_area(plate), 63.5 * 63.5, 1e-9 + 63.5 * 63.5 * 0.01);
  const Planform ring = quarter_disc({10.0, 60.0, 1.0, 4.0, true});
  for (const int id : ring.outer) {
    EXPECT_NEAR(ring.points_mm[static_cast<std::size_t>(id)].norm(), 60.0, 1e-12);
  }
  EXPECT_THROW((void)quarter_disc({25.4, 20.0, 2.0}), std::invalid_argument);
  EXPECT_THROW((void)quarter_disc({25.4, 0.0, -1.0}), std::invalid_argument);
}

TEST(Planform, ExtrusionStacksTiedLayersWithNamedSets) {
  const Planform disc = quarter_disc({10.0, 0.0, 2.0});
  const Mesh m = extrude(disc, {{"muscle", 2, 3, 0.0, 6.0}, {"skin", 0, 2, 6.0, 7.5}},
                         [](double x, double y) { return -0.01 * (x * x + y * y); });
  m.validate();
  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[0].elements.size(), 3 * disc.quads.size());
  EXPECT_EQ(m.blocks[1].material, 0);
  const auto np = disc.points_mm.size();
  EXPECT_EQ(m.node_set("top").nodes.size(), np);
  EXPECT_EQ(m.node_set("all").nodes.size(), 6 * np);
  EXPECT_EQ(m.node_set("skin_nodes").nodes.size(), 3 * np); // interface shared with muscle
  EXPECT_EQ(m.node_set("circle").nodes.size(), 6 * disc.circle.size());
  EXPECT_DOUBLE_EQ(m.coordinates_mm[static_cast<std::size_t>(m.node_set("centre_top").nodes[0])](2),
                   7.5);
  for (const int id : m.node_set("symmetry_x").nodes) {
    EXPECT_EQ(m.coordinates_mm[static_cast<std::size_t>(id)](0), 0.0);
  }
  EXPECT_THROW((void)extrude(disc, {{"a", 0, 1, 0.0, 1.0}, {"b", 0, 1, 2.0, 3.0}}),
               std::invalid_argument);
}

} // namespace
} // namespace dermadyn::mesh

namespace dermadyn::mesh {
namespace {

TEST(LayeredCylinder, PectoralAndAbdominalModelsHaveTheirSizeAndFineZone) {
  // Table 14 layers; fine zone 2.5 impactor radii (8.636 mm) at 1 mm.
  const auto model = [](double radius, double skin, double adipose, double muscle) {
    return layered_cylinder({radius,
                             2.5 * 8.636,
                             1.0,
                             4.0,
                             {{"skin", 0, skin}, {"adipose", 1, adipose}, {"muscle", 2, muscle}},
                             2});
  };
  const Mesh pm = model(60.0, 1.52, 4.72, 14.94);
  pm.validate();
  EXPECT_GT(pm.element_count(), 5000);
  EXPECT_LT(pm.element_count(), 20000);
  const Mesh ra = model(125.0, 2.12, 14.5, 17.59);
  ra.validate();
  EXPECT_GT(ra.element_count(), 15000);
  EXPECT_LT(ra.element_count(), 60000);
  std::printf("measured: layered cylinder elements PM 60 mm / RA 125 mm: %d / %d\n",
              pm.element_count(), ra.element_count());
  ASSERT_EQ(pm.blocks.size(), 3u);
  EXPECT_EQ(pm.blocks[2].name, "skin");                       // stacked bottom to top
  const std::size_t quads = pm.blocks[2].elements.size() / 2; // two elements through the skin
  EXPECT_EQ(pm.blocks[2].elements.size() % quads, 0u);
  // Skin surface at z = 0, base at -21.18; fine elements under the impactor.
  double z_min = 0.0;
  double z_max = -1.0;
  for (const tensor::Vec3& x : pm.coordinates_mm) {
    z_min = std::min(z_min, x(2));
    z_max = std::max(z_max, x(2));
  }
  EXPECT_NEAR(z_max, 0.0, 1e-12);
  EXPECT_NEAR(z_min, -(1.52 + 4.72 + 14.94), 1e-9);
  for (const Hex8& e : pm.blocks[2].elements) {
    const tensor::Vec3& a = pm.coordinates_mm[static_cast<std::size_t>(e[0])];
    const tensor::Vec3& b = pm.coordinates_mm[static_cast<std::size_t>(e[1])];
    if (a.head<2>().norm() < 2.5 * 8.636 - 1.0) {
      EXPECT_LE((a - b).norm(), 1.0 + 1e-9); // in-plane edge within the fine zone
    }
  }
  for (const int id : pm.node_set("outer").nodes) {
    EXPECT_NEAR(pm.coordinates_mm[static_cast<std::size_t>(id)].head<2>().norm(), 60.0, 1e-9);
  }
  EXPECT_THROW((void)model(60.0, 0.0, 4.7, 14.9), std::invalid_argument); // no skin
}

/// Element thicknesses of `block` in the element column at the axis, thinnest first.
std::vector<double> column_thicknesses(const Mesh& m, const std::string& block) {
  std::vector<double> t;
  for (const ElementBlock& b : m.blocks) {
    if (b.name != block) {
      continue;
    }
    for (const Hex8& e : b.elements) {
      const tensor::Vec3& x0 = m.coordinates_mm[static_cast<std::size_t>(e[0])];
      if (x0.head<2>().norm() < 1e-12) { // the element at the axis: node 0 on it
        const tensor::Vec3& x4 = m.coordinates_mm[static_cast<std::size_t>(e[4])];
        t.push_back(x4(2) - x0(2));
      }
    }
  }
  std::sort(t.begin(), t.end());
  return t;
}

TEST(LayeredCylinder, ThicknessSizeSetsTheSkinAndAdiposeDivisionsApartFromThePlanform) {
  // 2 mm in the plane; through the depth the thickness size (0: the in-plane size).
  const auto model = [](double thickness_size, int skin_elements) {
    LayeredCylinderSpec s{60.0,
                          2.5 * 8.636,
                          2.0,
                          4.0,
                          {{"skin", 0, 1.52}, {"adipose", 1, 4.72}, {"muscle", 2, 14.94}},
                          skin_elements};
    s.thickness_size_mm = thickness_size;
    return layered_cylinder(s);
  };
  const Mesh coarse = model(0.0, 2);
  const Mesh thin = model(1.0, 2);
  const Mesh four = model(0.5, 2);
  const Mesh six = model(1.0, 6);
  for (const Mesh* m : {&coarse, &thin, &four, &six}) {
    m->validate();
  }
  // Same planform: the skin's element count per layer does not change.
  const std::size_t quads = coarse.blocks[2].elements.size() / 2;
  EXPECT_EQ(thin.blocks[2].elements.size(), 2 * quads);
  EXPECT_EQ(four.blocks[2].elements.size(), 4 * quads); // ceil(1.52 / 0.5)
  EXPECT_EQ(six.blocks[2].elements.size(), 6 * quads);  // the least number wins
  // Adipose: elements of about 2 mm (two) against about 1 mm growing downwards (four).
  const std::vector<double> a2 = column_thicknesses(coarse, "adipose");
  const std::vector<double> a1 = column_thicknesses(thin, "adipose");
  ASSERT_EQ(a2.size(), 2u);
  ASSERT_EQ(a1.size(), 4u);
  EXPECT_NEAR(a1.front(), 1.0, 0.1); // the thinnest at the skin
  EXPECT_GT(a1.back(), a1.front());
  double total = 0.0;
  for (const double t : a1) {
    total += t;
  }
  EXPECT_NEAR(total, 4.72, 1e-9);
  // The muscle still grows to about the coarse size at the base.
  const std::vector<double> m1 = column_thicknesses(thin, "muscle");
  EXPECT_GT(m1.back(), 3.0);
  EXPECT_LT(m1.back(), 5.0);
}

TEST(LayeredCylinder, LeastElementThicknessCoarsensOneLayerAlone) {
  // The study mesh (1.5 mm in the plane, 1 mm through the skin) with the muscle's elements
  // at least 3 mm thick: the skin and adipose columns stay as they were.
  const auto model = [](double muscle_least) {
    LayeredCylinderSpec s{
        60.0,
        2.5 * 8.636,
        1.5,
        4.0,
        {{"skin", 0, 1.52}, {"adipose", 1, 4.72}, {"muscle", 2, 14.94, muscle_least}},
        2};
    s.thickness_size_mm = 1.0;
    return layered_cylinder(s);
  };
  const Mesh graded = model(0.0);
  const Mesh thick = model(3.0);
  graded.validate();
  thick.validate();
  EXPECT_EQ(column_thicknesses(thick, "skin"), column_thicknesses(graded, "skin"));
  EXPECT_EQ(column_thicknesses(thick, "adipose"), column_thicknesses(graded, "adipose"));
  const std::vector<double> m0 = column_thicknesses(graded, "muscle");
  const std::vector<double> m3 = column_thicknesses(thick, "muscle");
  EXPECT_LT(m0.front(), 1.6); // graded on from the adipose's 1.39 mm
  EXPECT_GT(m3.front(), 2.9); // the least thickness, within the rounding of the count
  EXPECT_LT(m3.size(), m0.size());
  double total = 0.0;
  for (const double t : m3) {
    total += t;
  }
  EXPECT_NEAR(total, 14.94, 1e-9);
  EXPECT_LT(thick.element_count(), graded.element_count());
  EXPECT_THROW((void)model(-1.0), std::invalid_argument);
  LayeredCylinderSpec top{60.0, 20.0, 1.5, 4.0, {{"skin", 0, 1.52, 1.0}, {"muscle", 2, 14.94}}, 2};
  EXPECT_THROW((void)layered_cylinder(top), std::invalid_argument); // the top layer's is not used
}

} // namespace
} // namespace dermadyn::mesh
