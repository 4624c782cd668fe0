// The LS-DYNA keyword export: every set-up's model whole in its deck (read back card by card
// with a small fixed-format reader), the sub-tissue mapping, and the rigid bodies' shells.
#include "cases/case_file.hpp"
#include "cases/lsdyna_deck.hpp"
#include "cases/lsdyna_rigid_shells.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <unistd.h>

namespace dermadyn::cases {
namespace {

using tensor::Vec3;

// ---- a small reader of the fixed format the writer uses ----

struct Keyword {
  std::string name;
  std::vector<std::string> lines; ///< data lines, comments dropped
};

std::vector<Keyword> keywords(const std::string& deck) {
  std::vector<Keyword> out;
  std::istringstream in(deck);
  std::string line;
  while (std::getline(in, line)) {
    EXPECT_LE(line.size(), 80u) << line;
    if (line.empty() || line[0] == '$') {
      continue;
    }
    if (line[0] == '*') {
      out.push_back({line, {}});
    } else {
      EXPECT_FALSE(out.empty()) << "a data line before the first keyword: " << line;
      out.back().lines.push_back(line);
    }
  }
  return out;
}

std::string field(const std::string& line, std::size_t start, std::size_t width) {
  if (start >= line.size()) {
    return {};
  }
  std::string f = line.substr(start, width);
  f.erase(0, f.find_first_not_of(' '));
  f.erase(f.find_last_not_of(' ') + 1);
  return f;
}

double real(const std::string& line, std::size_t start, std::size_t width = 10) {
  const std::string f = field(line, start, width);
  if (f.empty()) {
    return 0.0;
  }
  std::size_t used = 0;
  const double v = std::stod(f, &used);
  EXPECT_EQ(used, f.size()) << "not a number: '" << f << "' in " << line;
  return v;
}

long integer(const std::string& line, std::size_t start, std::size_t width = 10) {
  const std::string f = field(line, start, width);
  if (f.empty()) {
    return 0;
  }
  std::size_t used = 0;
  const long v = std::stol(f, &used);
  EXPECT_EQ(used, f.size()) << "not an integer: '" << f << "' in " << line;
  return v;
}

/// Field k (0-based) of a 10-character-field line.
double r(const std::string& line, std::size_t k) {
  return real(line, 10 * k);
}
long n(const std::string& line, std::size_t k) {
  return integer(line, 10 * k);
}

/// What the deck defines, read back.
struct Deck {
  std::vector<Keyword> all;
  std::vector<Vec3> nodes;
  std::vector<std::array<long, 10>> solids; ///< eid, pid, n1..n8
  std::vector<std::array<long, 6>> shells;  ///< eid, pid, n1..n4
  std::map<long, long> section_elform;
  std::map<long, std::array<long, 3>> parts; ///< pid -> secid, mid, hgid
  std::map<long, std::string> materials;     ///< mid -> keyword
  std::map<long, std::string> set_names;     ///< sid -> title
  std::map<long, std::vector<long>> sets;
  std::set<long> curves;
  std::vector<long> curve_refs;
  std::vector<long> set_refs;

  explicit Deck(const std::string& text) : all(keywords(text)) {
    for (const Keyword& k : all) {
      read(k);
    }
  }

  void read(const Keyword& k) {
    const std::vector<std::string>& l = k.lines;
    if (k.name == "*NODE") {
      for (const std::string& s : l) {
        EXPECT_EQ(integer(s, 0, 8), long(nodes.size()) + 1);
        nodes.emplace_back(real(s, 8, 16), real(s, 24, 16), real(s, 40, 16));
      }
    } else if (k.name == "*ELEMENT_SOLID") {
      for (const std::string& s : l) {
        std::array<long, 10> e{};
        for (std::size_t i = 0; i < 10; ++i) {
          e[i] = integer(s, 8 * i, 8);
        }
        solids.push_back(e);
      }
    } else if (k.name == "*ELEMENT_SHELL") {
      for (const std::string& s : l) {
        std::array<long, 6> e{};
        for (std::size_t i = 0; i < 6; ++i) {
          e[i] = integer(s, 8 * i, 8);
        }
        shells.push_back(e);
      }
    } else if (k.name == "*SECTION_SOLID" || k.name == "*SECTION_SHELL") {
      section_elform[n(l.at(0), 0)] = n(l.at(0), 1);
    } else if (k.name == "*PART" || k.name == "*PART_INERTIA") {
      parts[n(l.at(1), 0)] = {n(l.at(1), 1), n(l.at(1), 2), n(l.at(1), 4)};
    } else if (k.name.rfind("*MAT_", 0) == 0) {
      materials[n(l.at(0), 0)] = k.name;
    } else if (k.name == "*SET_NODE_LIST_TITLE") {
      const long sid = n(l.at(1), 0);
      set_names[sid] = l.at(0);
      for (std::size_t i = 2; i < l.size(); ++i) {
        for (std::size_t f = 0; 10 * f < l[i].size(); ++f) {
          sets[sid].push_back(n(l[i], f));
        }
      }
    } else if (k.name == "*DEFINE_CURVE_TITLE") {
      curves.insert(n(l.at(1), 0));
      double last = -1.0;
      for (std::size_t i = 2; i < l.size(); ++i) {
        const double t = real(l[i], 0, 20);
        EXPECT_GT(t, last) << "curve times increase";
        last = t;
        (void)real(l[i], 20, 20);
      }
    } else if (k.name == "*BOUNDARY_SPC_SET") {
      set_refs.push_back(n(l.at(0), 0));
    } else if (k.name == "*BOUNDARY_PRESCRIBED_MOTION_SET") {
      set_refs.push_back(n(l.at(0), 0));
      curve_refs.push_back(n(l.at(0), 3));
    } else if (k.name == "*BOUNDARY_PRESCRIBED_MOTION_RIGID") {
      curve_refs.push_back(n(l.at(0), 3));
      EXPECT_EQ(materials.at(parts.at(n(l.at(0), 0))[1]), "*MAT_RIGID");
    } else if (k.name == "*CONTACT_AUTOMATIC_NODES_TO_SURFACE") {
      set_refs.push_back(n(l.at(0), 0));
      EXPECT_EQ(materials.at(parts.at(n(l.at(0), 1))[1]), "*MAT_RIGID");
    }
  }
};

/// A fresh folder of this test's own: ctest runs the tests of this program two at a time, and
/// several of them load the same set-up.
std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("dermadyn_lsdyna_" + name + "_" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                    std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

LoadedCase load(const std::string& setup,
                const std::vector<std::pair<std::string, std::string>>& keys = {}) {
  const auto file = scratch(setup) / "case.yaml";
  std::ofstream(file) << case_yaml(setups::find_setup(setup), keys);
  return load_case(file.string());
}

/// Whether model element e (block order) is selectively reduced.
bool selective(const solver::Model& m, std::size_t e) {
  const auto& one = m.controls.one_point_elements;
  std::size_t base = 0;
  for (const mesh::ElementBlock& b : m.mesh.blocks) {
    if (e < base + b.elements.size()) {
      return m.controls.selective(b.name) && std::find(one.begin(), one.end(), e) == one.end();
    }
    base += b.elements.size();
  }
  return false;
}

void expect_whole(const solver::Model& m, const Deck& d, const std::string& setup) {
  SCOPED_TRACE(setup);
  ASSERT_FALSE(d.all.empty());
  EXPECT_EQ(d.all.front().name, "*KEYWORD");
  EXPECT_EQ(d.all.back().name, "*END");
  // Nodes: the model's first, each within a rounding of its coordinates (16 characters hold
  // 14 to 17 significant digits).
  ASSERT_GE(d.nodes.size(), std::size_t(m.mesh.node_count()));
  for (std::size_t i = 0; i < m.mesh.coordinates_mm.size(); ++i) {
    const Vec3& x = m.mesh.coordinates_mm[i];
    EXPECT_LE((d.nodes[i] - x).norm(), 1e-13 * std::max(1.0, x.norm())) << "node " << i + 1;
  }
  // Solids: the model's connectivity, each in a part whose section is its formulation and
  // whose material is its block's.
  ASSERT_EQ(d.solids.size(), std::size_t(m.mesh.element_count()));
  std::size_t e = 0;
  for (const mesh::ElementBlock& b : m.mesh.blocks) {
    for (const mesh::Hex8& h : b.elements) {
      const std::array<long, 10>& s = d.solids[e];
      EXPECT_EQ(s[0], long(e) + 1);
      for (std::size_t a = 0; a < 8; ++a) {
        EXPECT_EQ(s[2 + a], h[a] + 1);
      }
      const std::array<long, 3>& part = d.parts.at(s[1]);
      EXPECT_EQ(d.section_elform.at(part[0]), selective(m, e) ? 2 : 1) << "element " << e + 1;
      EXPECT_EQ(part[1], b.material + 1);
      ++e;
    }
  }
  for (std::size_t i = 0; i < m.materials.size(); ++i) {
    EXPECT_TRUE(d.materials.count(long(i) + 1)) << "material " << i + 1;
  }
  // Rigid bodies: shells on rigid parts, on nodes after the model's.
  EXPECT_EQ(d.shells.empty(), m.bodies.empty());
  for (const std::array<long, 6>& s : d.shells) {
    EXPECT_EQ(d.materials.at(d.parts.at(s[1])[1]), "*MAT_RIGID");
    for (std::size_t a = 2; a < 6; ++a) {
      EXPECT_GT(s[a], m.mesh.node_count());
      EXPECT_LE(s[a], long(d.nodes.size()));
    }
  }
  // Node sets: every one named exists with the model's nodes; every curve named exists.
  for (const long sid : d.set_refs) {
    ASSERT_TRUE(d.sets.count(sid)) << "node set " << sid;
    std::vector<long> expected;
    for (const int node : m.mesh.node_set(d.set_names.at(sid)).nodes) {
      expected.push_back(node + 1);
    }
    EXPECT_EQ(d.sets.at(sid), expected) << d.set_names.at(sid);
  }
  for (const long lcid : d.curve_refs) {
    EXPECT_TRUE(d.curves.count(lcid)) << "curve " << lcid;
  }
}

TEST(LsdynaDeck, EverySetupsModelIsWholeInItsDeck) {
  for (const setups::Setup& s : setups::setups()) {
    const LoadedCase c = load(std::string(s.name));
    const std::string text = lsdyna_deck(c.run.model, {"test", "case.yaml"});
    expect_whole(c.run.model, Deck(text), std::string(s.name));
  }
}

TEST(LsdynaDeck, FreeRigidBodiesCarryTheirMassAndVelocity) {
  const LoadedCase c = load("indentation");
  const Deck d(lsdyna_deck(c.run.model, {"test", "case.yaml"}));
  const solver::RigidBody& indenter = c.run.model.bodies.at(0);
  int inertia = 0;
  for (const Keyword& k : d.all) {
    if (k.name != "*PART_INERTIA") {
      continue;
    }
    ++inertia;
    EXPECT_EQ(k.lines.at(0), indenter.name);
    EXPECT_DOUBLE_EQ(r(k.lines.at(2), 3), indenter.mass_g);
    EXPECT_DOUBLE_EQ(r(k.lines.at(4), 2), indenter.initial_velocity_mm_per_ms(2));
  }
  EXPECT_EQ(inertia, 1); // the plates are held (*MAT_RIGID CON1 = CON2 = 7)
  int held = 0;
  for (const Keyword& k : d.all) {
    held += k.name == "*MAT_RIGID" && n(k.lines.at(1), 1) == 7 ? 1 : 0;
  }
  EXPECT_EQ(held, 2);
}

TEST(LsdynaDeck, ADrivenBodyHasItsMotionAndItsOtherDirectionsHeld) {
  const LoadedCase c = load("sam-relaxation");
  const Deck d(lsdyna_deck(c.run.model, {"test", "case.yaml"}));
  int motions = 0;
  for (const Keyword& k : d.all) {
    if (k.name == "*BOUNDARY_PRESCRIBED_MOTION_RIGID") {
      ++motions;
      EXPECT_EQ(n(k.lines.at(0), 1), 3); // z
    }
    if (k.name == "*PART_INERTIA") {
      ADD_FAILURE() << "a driven body has no inertia card";
    }
  }
  EXPECT_EQ(motions, 1);
}

TEST(LsdynaDeck, TheSubTissuesKeepTheirInstantaneousAndLongTimeModuli) {
  const auto muscle = std::get<material::OgdenProny>(material::builtin("muscle"));
  solver::Model m;
  m.mesh.coordinates_mm = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
                           Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};
  m.mesh.blocks = {{"muscle", 0, {{0, 1, 2, 3, 4, 5, 6, 7}}}};
  m.materials = {muscle};
  const Deck d(lsdyna_deck(m, {"test", "none"}));
  const auto card = std::find_if(d.all.begin(), d.all.end(),
                                 [](const Keyword& k) { return k.name == "*MAT_OGDEN_RUBBER"; });
  ASSERT_NE(card, d.all.end());
  const material::OgdenPronyParameters& p = muscle.parameters();
  const material::OgdenHill elastic(p.ogden);
  double long_time = 0.0; // LS-DYNA's hyperelastic shear modulus 1/2 sum mu a
  for (std::size_t j = 0; j < p.ogden.terms.size(); ++j) {
    long_time += 0.5 * r(card->lines.at(1), j) * r(card->lines.at(2), j);
  }
  double prony = 0.0;
  for (std::size_t i = 0; i < p.prony.terms.size(); ++i) {
    prony += r(card->lines.at(3 + i), 0);
    EXPECT_DOUBLE_EQ(r(card->lines.at(3 + i), 1), p.prony.terms[i].beta_per_ms);
  }
  const double g0 = elastic.shear_modulus_MPa();
  // Within the rounding of 10-character fields (7 to 9 significant digits).
  EXPECT_NEAR(long_time + prony, g0, 1e-6 * g0); // instantaneous
  double g_inf = 1.0;
  for (const material::PronyTerm& t : p.prony.terms) {
    g_inf -= t.g;
  }
  EXPECT_NEAR(long_time, g_inf * g0, 1e-6 * g0);
  const double nu = r(card->lines.at(0), 2);
  const double k = 2.0 * long_time * (1.0 + nu) / (3.0 * (1.0 - 2.0 * nu));
  EXPECT_NEAR(k, elastic.bulk_modulus_MPa(), 1e-3 * elastic.bulk_modulus_MPa());
}

TEST(LsdynaDeck, RefusesTheTransverselyIsotropicSkin) {
  const LoadedCase c = load("single-element", {{"material", "skin-average-ti"}});
  EXPECT_THROW(
      {
        try {
          (void)lsdyna_deck(c.run.model, {"test", "case.yaml"});
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("skin-average-ti"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

// ---- the rigid bodies' shells ----

std::vector<solver::Shape> shapes() {
  return {solver::Sphere{Vec3(1, 2, 3), 8.636},
          solver::Cylinder{Vec3(0, 0, 5), Vec3(0, 0, -1), 20.0, 30.0, 0.0},
          solver::Cylinder{Vec3(0, 0, 5), Vec3(0, 0, -1), 6.35, 20.0, 6.35},
          solver::Cylinder{Vec3(0, 0, 5), Vec3(0, 0, -1), 20.0, 30.0, 2.0},
          solver::Plane{Vec3(0, 0, -1), Vec3(0, 0, 1)},
          solver::HolePlate{Vec3(0, 0, 3), Vec3(0, 0, -1), 25.4, 1.0},
          solver::Tube{Vec3(0, 0, 0), Vec3(0, 0, 1), 38.1}};
}

std::vector<Vec3> block_extent() {
  std::vector<Vec3> x;
  for (int i = 0; i <= 4; ++i) {
    for (int j = 0; j <= 4; ++j) {
      x.emplace_back(10.0 * i, 10.0 * j, 0.0);
      x.emplace_back(10.0 * i, 10.0 * j, 3.0);
    }
  }
  return x;
}

double area(const ShellMesh& m) {
  double a = 0.0;
  for (const std::array<int, 4>& s : m.shells) {
    const auto x = [&](int k) { return m.nodes_mm[static_cast<std::size_t>(s[k])]; };
    a += 0.5 * (x(2) - x(0)).cross(x(3) - x(1)).norm();
  }
  return a;
}

TEST(RigidShells, EveryNodeLiesHalfAThicknessInsideTheSurface) {
  const double t = 0.1;
  for (const solver::Shape& shape : shapes()) {
    SCOPED_TRACE(solver::shape_kind(shape));
    const ShellMesh m = rigid_shell_mesh(shape, block_extent(), t);
    ASSERT_FALSE(m.shells.empty());
    for (const Vec3& x : m.nodes_mm) {
      EXPECT_NEAR(solver::distance(shape, x, Vec3::Zero()).distance_mm, -0.5 * t, 1e-9);
    }
    for (const std::array<int, 4>& s : m.shells) {
      for (const int k : s) {
        ASSERT_GE(k, 0);
        ASSERT_LT(std::size_t(k), m.nodes_mm.size());
      }
    }
  }
}

TEST(RigidShells, SphereAndCylinderAreasMatchTheirClosedForms) {
  const double t = 0.1;
  const double pi = std::numbers::pi;
  const double R = 8.636 - 0.5 * t;
  EXPECT_NEAR(area(rigid_shell_mesh(shapes()[0], {}, t)), 4.0 * pi * R * R,
              0.01 * 4.0 * pi * R * R);
  // A cylinder with rounded ends: two discs, the side, two quarter tori (all offset by t/2).
  const std::vector<solver::Shape> all = shapes();
  for (const std::size_t i : {1, 2, 3}) {
    const auto& c = std::get<solver::Cylinder>(all[i]);
    const double r = c.radius_mm - 0.5 * t;
    const double re = std::max(0.0, c.edge_radius_mm - 0.5 * t);
    const double l = c.length_mm - t;
    const double exact = 2.0 * pi * (r - re) * (r - re) + 2.0 * pi * r * (l - 2.0 * re) +
                         2.0 * 2.0 * pi * re * ((r - re) * 0.5 * pi + re);
    EXPECT_NEAR(area(rigid_shell_mesh(all[i], {}, t)), exact, 0.01 * exact) << i;
  }
}

TEST(RigidShells, OpenSurfacesCoverTheMesh) {
  const std::vector<Vec3> extent = block_extent();
  const std::vector<solver::Shape> all = shapes();
  for (const std::size_t i : {4, 5, 6}) {
    const solver::Shape& shape = all[i];
    SCOPED_TRACE(solver::shape_kind(shape));
    const ShellMesh m = rigid_shell_mesh(shape, extent, 0.1);
    Vec3 low = m.nodes_mm.front();
    Vec3 high = low;
    for (const Vec3& x : m.nodes_mm) {
      low = low.cwiseMin(x);
      high = high.cwiseMax(x);
    }
    for (const Vec3& x : extent) {
      const solver::SurfaceDistance d = solver::distance(shape, x, Vec3::Zero());
      const Vec3 foot = x - d.distance_mm * d.normal; // the nearest surface point
      EXPECT_TRUE((foot.array() >= low.array() - 0.1).all() &&
                  (foot.array() <= high.array() + 0.1).all())
          << foot.transpose();
    }
  }
}

} // namespace
} // namespace dermadyn::cases
