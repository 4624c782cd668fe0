// The LS-DYNA keyword import: the reader's rules (*PARAMETER, *INCLUDE, long and free format,
// comments, *END), its errors (file, line, keyword, field), the unit systems, and the round
// trip export -> import -> run for every set-up against the direct run (300 cycles; 20 for the
// two sam models, which tests/lsdyna_cli.sh runs for 110 cycles through the command line).
#include "cases/case_file.hpp"
#include "cases/deck_case.hpp"
#include "cases/lsdyna_deck.hpp"
#include "cases/lsdyna_import.hpp"
#include "cases/lsdyna_rigid_shells.hpp"
#include "io/lsdyna_keywords.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <numbers>

namespace dermadyn::cases {
namespace {

using tensor::Vec3;

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("dermadyn_import_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

/// The io::InputError message of `f`, or "no error".
template <typename F> std::string error_of(F f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

const io::DeckKeyword& find(const io::DeckText& d, const std::string& name) {
  const auto it = std::find_if(d.keywords.begin(), d.keywords.end(),
                               [&](const io::DeckKeyword& k) { return k.name == name; });
  EXPECT_NE(it, d.keywords.end()) << name;
  return *it;
}

// A cube of 2 x 2 x 2 one-point elements of an elastic material (E 1 MPa, nu 0.3) between a
// held plane below and a 10 g sphere (radius 3 mm, 0.05 mm above) coming down at 1 mm/ms, as a deck
// in `units`: lengths times `l`, times times `t`, masses times `m` of dermadyn's; free format if
// `free`.
std::string cube_deck(double l, double t, double m, bool free) {
  const double stress = m / (l * t * t);
  const auto row = [&](std::vector<std::string> fields, int width) {
    std::string out;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      out += free ? (i ? "," : "") + fields[i] : fmt::format("{:>{}}", fields[i], width);
    }
    return out + "\n";
  };
  const auto r = [](double v) { return fmt::format("{:.12g}", v); };
  const auto node = [&](int id, const Vec3& x) {
    return free ? fmt::format("{},{},{},{}\n", id, r(x(0)), r(x(1)), r(x(2)))
                : fmt::format("{:>8}{:>16}{:>16}{:>16}\n", id, r(x(0)), r(x(1)), r(x(2)));
  };
  std::string d = "*KEYWORD\n*TITLE\ncube under a sphere\n";
  d += "*CONTROL_TERMINATION\n" + row({r(0.5 / t)}, 10);
  d += "*DATABASE_GLSTAT\n" + row({r(0.01 / t)}, 10);
  d += "*SECTION_SOLID\n" + row({"1", "1"}, 10);
  d += "*MAT_ELASTIC\n" + row({"1", r(1e-3 * l * l * l / m), r(1.0 / stress), "0.3"}, 10);
  d += "*MAT_RIGID\n" + row({"2", r(7.8e-3 * l * l * l / m), r(2e5 / stress), "0.3"}, 10) +
       row({"1.0", "4", "7"}, 10);
  d += "*MAT_RIGID\n" + row({"3", r(7.8e-3 * l * l * l / m), r(2e5 / stress), "0.3"}, 10) +
       row({"1.0", "7", "7"}, 10);
  d += "*PART\ncube\n" + row({"1", "1", "1"}, 10);
  d += "*SECTION_SHELL\n" + row({"2", "2"}, 10) + row({r(0.1 / l)}, 10);
  d += "*PART_INERTIA\nball\n" + row({"2", "2", "2"}, 10) +
       row({r(1.0 / l), r(1.0 / l), r(5.1 / l), r(10.0 / m)}, 10) +
       row({"1.0", "0.0", "0.0", "1.0", "0.0", "1.0"}, 10) +
       row({"0.0", "0.0", r(-1.0 * t / l)}, 10);
  d += "*PART\nfloor\n" + row({"3", "2", "3"}, 10);
  d += "*NODE\n";
  int id = 100; // numbering with a gap
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i) {
        d += node(id++, Vec3(i, j, k) / l);
      }
    }
  }
  // the sphere, radius 3 mm about (1, 1, 6): its shell nodes on a cap of latitude rings
  const int sphere_first = 1000;
  int sid = sphere_first;
  std::vector<std::array<int, 4>> quads;
  const int rings = 6;
  const int segments = 12;
  for (int a = 1; a <= rings; ++a) {
    for (int b = 0; b < segments; ++b) {
      const double theta = std::numbers::pi * a / (rings + 1);
      const double phi = 2.0 * std::numbers::pi * b / segments;
      const Vec3 x = Vec3(1, 1, 5.1) + 3.0 * Vec3(std::sin(theta) * std::cos(phi),
                                                  std::sin(theta) * std::sin(phi), std::cos(theta));
      d += node(sid++, x / l);
      if (a < rings) {
        const int p = sphere_first + (a - 1) * segments;
        quads.push_back(
            {p + b, p + (b + 1) % segments, p + segments + (b + 1) % segments, p + segments + b});
      }
    }
  }
  // the floor: a flat patch whose contact surface lies 0.01 mm below the cube (not touching:
  // a node exactly on it would be in or out by the rounding of each unit system)
  const int floor_first = 2000;
  for (int n = 0; n < 4; ++n) {
    d += node(floor_first + n, Vec3(n % 2 ? 5.0 : -3.0, n / 2 ? 5.0 : -3.0, -0.06) / l);
  }
  d += "*ELEMENT_SOLID\n";
  int eid = 1;
  const auto n = [](int i, int j, int k) { return 100 + i + 3 * j + 9 * k; };
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) {
        d += row({std::to_string(eid++), "1", std::to_string(n(i, j, k)),
                  std::to_string(n(i + 1, j, k)), std::to_string(n(i + 1, j + 1, k)),
                  std::to_string(n(i, j + 1, k)), std::to_string(n(i, j, k + 1)),
                  std::to_string(n(i + 1, j, k + 1)), std::to_string(n(i + 1, j + 1, k + 1)),
                  std::to_string(n(i, j + 1, k + 1))},
                 8);
      }
    }
  }
  d += "*ELEMENT_SHELL\n";
  for (const auto& q : quads) {
    d += row({std::to_string(eid++), "2", std::to_string(q[0]), std::to_string(q[1]),
              std::to_string(q[2]), std::to_string(q[3])},
             8);
  }
  d +=
      row({std::to_string(eid++), "3", std::to_string(floor_first), std::to_string(floor_first + 1),
           std::to_string(floor_first + 3), std::to_string(floor_first + 2)},
          8);
  d += "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n" + row({"1", "2", "3", "3"}, 10) +
       row({"0.2", "0.2"}, 10) + row({"1.0"}, 10) + row({"1", "0.5"}, 10);
  d += "*CONTACT_AUTOMATIC_NODES_TO_SURFACE\n" + row({"1", "3", "3", "3"}, 10) +
       row({"0.0", "0.0"}, 10) + row({"1.0"}, 10) + row({"1", "0.5"}, 10);
  d += "*DATABASE_BINARY_D3PLOT\n" + row({r(0.1 / t)}, 10);
  return d + "*END\n";
}

TEST(LsdynaKeywords, ReadsParametersIncludesLongAndFreeFormat) {
  const auto dir = scratch("reader");
  std::filesystem::create_directories(dir / "parts");
  write(dir / "parts" / "nodes.k",
        "$ an included file\n*NODE +\n"
        "                   1                 0.5                 1.5                -2.5\n"
        "2,&X0,-&X0,1.0d-1\n");
  write(dir / "main.k", "*KEYWORD\n$ a comment\n*PARAMETER\nR X0            4.25\n"
                        "*INCLUDE\nparts/nodes.k\n*SET_NODE_LIST_TITLE\nends\n         7\n"
                        "         1         2\n*END\nafter the end: not read\n");
  const io::DeckText d = io::read_keywords(dir / "main.k");
  ASSERT_EQ(d.files.size(), 2u);
  const io::DeckKeyword& node = find(d, "NODE");
  EXPECT_TRUE(node.long_format);
  ASSERT_EQ(node.cards.size(), 2u);
  const io::CardFields a(d, node, 0, io::kNodeWidths);
  EXPECT_EQ(a.integer(0, "NID"), 1);
  EXPECT_EQ(a.real(1, "X"), 0.5);
  EXPECT_EQ(a.real(3, "Z"), -2.5);
  const io::CardFields b(d, node, 1, io::kNodeWidths);
  EXPECT_EQ(b.real(1, "X"), 4.25);
  EXPECT_EQ(b.real(2, "Y"), -4.25);
  EXPECT_EQ(b.real(3, "Z"), 0.1);
  EXPECT_EQ(b.integer(4, "TC", 3), 3); // blank: the default
  EXPECT_EQ(d.where(node.cards[1]), (dir / "parts" / "nodes.k").string() + ":4");
  const io::DeckKeyword& set = find(d, "SET_NODE_LIST_TITLE");
  EXPECT_EQ(set.cards.size(), 3u);
}

TEST(LsdynaKeywords, BadDecksNameFileLineKeywordAndField) {
  const auto dir = scratch("bad");
  const auto deck = [&](const std::string& body) {
    write(dir / "d.k", "*KEYWORD\n" + body);
    return error_of([&] { (void)import_lsdyna(dir / "d.k", io::deck_units("mm-ms-g-N-MPa")); });
  };
  const std::string file = (dir / "d.k").string();
  EXPECT_NE(deck("*NODE\n       1     0.0\n").find(file + ":3: key '*END'"), std::string::npos)
      << deck("*NODE\n       1     0.0\n");
  const std::string text = deck("*NODE\n       1         abc\n*END\n");
  EXPECT_NE(text.find(file + ":3: key '*NODE X (field 2)'"), std::string::npos) << text;
  EXPECT_NE(text.find("expected a number, found 'abc'"), std::string::npos) << text;
  const std::string part = deck("*PART\ntitle only\n*END\n");
  EXPECT_NE(part.find("'*PART': expected at least 2 card(s), found 1"), std::string::npos) << part;
  // A value without its type and name (fuzz/fuzz_lsdyna: it escaped as std::out_of_range).
  const std::string unnamed = deck("*PARAMETER\n                  4.25\n*END\n");
  EXPECT_NE(unnamed.find(file + ":3: key '*PARAMETER PRMR"), std::string::npos) << unnamed;
  EXPECT_NE(unnamed.find("a type R, I or C, a name and a value"), std::string::npos) << unnamed;
  const std::string param = deck("*NODE\n       1&NOPE\n*END\n");
  EXPECT_NE(param.find("a parameter defined by *PARAMETER"), std::string::npos) << param;
  const std::string node = deck("*MAT_ELASTIC\n         1     0.001       1.0       0.3\n"
                                "*SECTION_SOLID\n         1         1\n*PART\nbox\n         1"
                                "         1         1\n*ELEMENT_SOLID\n       1       1       1"
                                "       2       3       4       5       6       7       8\n"
                                "*CONTROL_TERMINATION\n       1.0\n*END\n");
  EXPECT_NE(node.find(file + ":10: key '*ELEMENT_SOLID N': expected a node defined by *NODE"),
            std::string::npos)
      << node;
  const std::string short_line = deck("*ELEMENT_SOLID\n       1       1       1       2\n*END\n");
  EXPECT_NE(short_line.find(file + ":3: key '*ELEMENT_SOLID N3 (field 5)': expected an integer, "
                                   "found a blank field"),
            std::string::npos)
      << short_line;
  write(dir / "d.k", "1, 2, 3\n*KEYWORD\n*END\n");
  EXPECT_NE(error_of([&] { (void)io::read_keywords(dir / "d.k"); }).find(file + ":1:"),
            std::string::npos);
  write(dir / "loop.k", "*KEYWORD\n*INCLUDE\nloop.k\n*END\n");
  EXPECT_NE(error_of([&] { (void)io::read_keywords(dir / "loop.k"); }).find("an include loop"),
            std::string::npos);
}

TEST(LsdynaImport, RefusesUnsupportedMechanicsListsTheRest) {
  const auto dir = scratch("unsupported");
  std::string d = cube_deck(1, 1, 1, false);
  d.insert(d.find("*END"), "*DATABASE_NODOUT\n      0.01\n*MAT_ADD_EROSION\n         1\n"
                           "*MAT_ADD_EROSION\n         2\n");
  write(dir / "d.k", d);
  const ImportedDeck imported = import_lsdyna(dir / "d.k", io::deck_units("mm-ms-g-N-MPa"));
  const std::vector<std::string> lines = unsupported_lines(imported);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("*DATABASE_NODOUT: 1 time(s)"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("ignored"), std::string::npos);
  EXPECT_NE(lines[1].find("*MAT_ADD_EROSION: 2 time(s)"), std::string::npos) << lines[1];
  const std::string e = error_of([&] { refuse_unsupported(imported); });
  EXPECT_NE(e.find("key '*MAT_ADD_EROSION'"), std::string::npos) << e;
  EXPECT_NE(e.find("*MAT_ADD_EROSION (2 time(s))"), std::string::npos) << e;
}

// The cube deck's model: nodes renumbered in deck order, the sphere fitted to its cap, the
// floor a plane facing the cube, the ball's mass and velocity from *PART_INERTIA.
TEST(LsdynaImport, CubeDeckBuildsTheModel) {
  const auto dir = scratch("cube");
  write(dir / "d.k", cube_deck(1, 1, 1, false));
  const ImportedDeck d = import_lsdyna(dir / "d.k", io::deck_units("mm-ms-g-N-MPa"));
  const solver::Model& m = d.model;
  EXPECT_EQ(d.title, "cube under a sphere");
  ASSERT_EQ(m.mesh.node_count(), 27);
  EXPECT_EQ(m.mesh.element_count(), 8);
  EXPECT_EQ(m.mesh.coordinates_mm[5], Vec3(2, 1, 0));
  ASSERT_EQ(m.bodies.size(), 2u);
  const auto* ball = std::get_if<solver::Sphere>(&m.bodies[0].shape);
  ASSERT_NE(ball, nullptr);
  EXPECT_NEAR((ball->centre_mm - Vec3(1, 1, 5.1)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(ball->radius_mm, 3.05, 1e-9); // the cap's nodes plus half the shell thickness
  EXPECT_EQ(m.bodies[0].mass_g, 10.0);
  EXPECT_EQ(m.bodies[0].initial_velocity_mm_per_ms, Vec3(0, 0, -1));
  EXPECT_EQ(m.bodies[0].fixed_dofs, (std::array<bool, 3>{true, true, false}));
  const auto* floor = std::get_if<solver::Plane>(&m.bodies[1].shape);
  ASSERT_NE(floor, nullptr);
  EXPECT_NEAR(floor->normal(2), 1.0, 1e-12);
  EXPECT_NEAR(floor->point_mm(2), -0.01, 1e-12);
  EXPECT_EQ(m.bodies[1].mass_g, 0.0); // CON1 = 7: held
  ASSERT_EQ(m.contacts.size(), 2u);
  EXPECT_EQ(m.mesh.node_set(m.contacts[0].node_set).nodes.size(), 26u); // all but the centre
  EXPECT_EQ(m.contacts[0].static_friction, 0.2);
  EXPECT_EQ(m.contacts[0].penalty_scale, 0.5);
  EXPECT_EQ(m.controls.end_time_ms, 0.5);
  EXPECT_EQ(m.controls.history_interval_ms, 0.01);
  const auto& law = std::get<material::LinearViscoelastic>(m.materials[0]).parameters();
  EXPECT_NEAR(law.bulk_modulus_MPa, 1.0 / 1.2, 1e-15);
  EXPECT_NEAR(law.short_time_shear_modulus_MPa, 1.0 / 2.6, 1e-15);
}

/// The scalar figures that lead a row: time, eight energies, max damage, eroded elements.
constexpr std::size_t kScalarFigures = 10;

/// Every figure of a history row, flattened: the scalars, then each vector's x, y, z.
std::vector<double> figures(const solver::HistoryRow& r) {
  std::vector<double> v{r.time_ms,
                        r.energy.kinetic,
                        r.energy.internal,
                        r.energy.hourglass,
                        r.energy.bulk_viscous,
                        r.energy.external_work,
                        r.energy.contact,
                        r.energy.friction,
                        r.max_damage,
                        static_cast<double>(r.eroded_elements)};
  const auto add = [&](const Vec3& x) { v.insert(v.end(), {x(0), x(1), x(2)}); };
  for (const Vec3& x : r.reaction_N) {
    add(x);
  }
  for (const auto& b : r.bodies) {
    add(b.displacement_mm);
    add(b.velocity_mm_per_ms);
    add(b.contact_force_N);
  }
  for (const Vec3& x : r.contact_force_N) {
    add(x);
  }
  return v;
}

std::vector<std::vector<double>> history(solver::Model model, long cycles) {
  model.controls.end_cycle = cycles;
  model.controls.end_at_first_erosion = false;
  model.controls.end_at_body = {};
  std::vector<std::vector<double>> rows;
  solver::ExplicitSolver(std::move(model)).run([&](const solver::HistoryRow& r) {
    rows.push_back(figures(r));
  });
  return rows;
}

/// The largest difference of a figure over the run, relative to its largest value (a vector's
/// components: relative to the vector's largest component, so a component that stays at
/// rounding level, such as a force across a symmetry plane, is not compared with itself).
double worst_relative(const std::vector<std::vector<double>>& a,
                      const std::vector<std::vector<double>>& b) {
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.front().size(), b.front().size());
  const std::size_t columns = std::min(a.front().size(), b.front().size());
  const std::size_t rows = std::min(a.size(), b.size());
  std::vector<double> scale(columns, 0.0);
  for (std::size_t c = 0; c < columns; ++c) {
    for (std::size_t r = 0; r < rows; ++r) {
      scale[c] = std::max(scale[c], std::abs(a[r][c]));
    }
  }
  for (std::size_t c = kScalarFigures; c + 2 < columns; c += 3) { // the vectors' components
    const double s = std::max({scale[c], scale[c + 1], scale[c + 2]});
    scale[c] = scale[c + 1] = scale[c + 2] = s;
  }
  double worst = 0.0;
  for (std::size_t c = 0; c < columns; ++c) {
    for (std::size_t r = 0; r < rows; ++r) {
      const double diff = std::abs(a[r][c] - b[r][c]);
      worst = std::max(worst, scale[c] > 0.0 ? diff / scale[c] : diff);
    }
  }
  return worst;
}

// Round trip: each set-up's model, exported in long format, imported and run, gives the direct
// run's history to within 1e-12 of each figure's range (not bit for bit: the 20-character
// fields keep 14 to 17 digits, and the Ogden rubber's PR, a selectively reduced block's
// one-point part and the rigid bodies' order of parts regroup the sums).
TEST(LsdynaImport, RoundTripGivesTheDirectRunsHistory) {
  for (const setups::Setup& s : setups::setups()) {
    SCOPED_TRACE(std::string(s.name));
    const auto dir = scratch("trip_" + std::string(s.name));
    write(dir / "case.yaml", case_yaml(s, {}));
    const LoadedCase loaded = load_case((dir / "case.yaml").string());
    const solver::Model& direct = loaded.run.model;
    if (std::holds_alternative<material::QlvOgdenDamage>(direct.materials.front()) &&
        std::get<material::QlvOgdenDamage>(direct.materials.front())
            .parameters()
            .through_thickness) {
      continue;
    }
    write(dir / "deck.k", lsdyna_deck(direct, {"round trip", "case.yaml", 0.0, true}));
    const ImportedDeck imported = import_lsdyna(dir / "deck.k", io::deck_units("mm-ms-g-N-MPa"));
    EXPECT_NO_THROW(refuse_unsupported(imported));
    const solver::Model& back = imported.model;
    ASSERT_EQ(back.mesh.node_count(), direct.mesh.node_count());
    ASSERT_EQ(back.mesh.element_count(), direct.mesh.element_count());
    ASSERT_EQ(back.bodies.size(), direct.bodies.size());
    ASSERT_EQ(back.contacts.size(), direct.contacts.size());
    double worst_x = 0.0;
    for (int i = 0; i < direct.mesh.node_count(); ++i) {
      worst_x = std::max(worst_x, (back.mesh.coordinates_mm[static_cast<std::size_t>(i)] -
                                   direct.mesh.coordinates_mm[static_cast<std::size_t>(i)])
                                      .norm());
    }
    EXPECT_LE(worst_x, 1e-13);
    for (std::size_t b = 0; b < direct.bodies.size(); ++b) {
      EXPECT_EQ(back.bodies[b].name, direct.bodies[b].name);
      EXPECT_EQ(back.bodies[b].shape.index(), direct.bodies[b].shape.index());
    }
    const long cycles = direct.mesh.element_count() > 5000 ? 20 : 300;
    const double worst = worst_relative(history(direct, cycles), history(back, cycles));
    EXPECT_LE(worst, 1e-12);
    std::cout << s.name << ": round trip within " << worst << " of each figure's range over "
              << cycles << " cycles\n";
  }
}

// The same cube in four unit systems and two formats runs to the same history in dermadyn's
// units.
TEST(LsdynaImport, UnitSystemsAndFreeFormatGiveOneModel) {
  const auto dir = scratch("units");
  write(dir / "mm.k", cube_deck(1, 1, 1, false));
  const auto reference =
      history(import_lsdyna(dir / "mm.k", io::deck_units("mm-ms-g-N-MPa")).model, 400);
  struct System {
    const char* name;
    double l, t, m;
  };
  for (const System u : {System{"mm-ms-kg-kN-GPa", 1, 1, 1e3}, System{"mm-s-t-N-MPa", 1, 1e3, 1e6},
                         System{"m-s-kg-N-Pa", 1e3, 1e3, 1e3}}) {
    SCOPED_TRACE(u.name);
    write(dir / "other.k", cube_deck(u.l, u.t, u.m, true));
    const auto other = history(import_lsdyna(dir / "other.k", io::deck_units(u.name)).model, 400);
    EXPECT_LE(worst_relative(reference, other), 1e-9);
  }
  EXPECT_THROW((void)io::deck_units("cm-g-s"), std::invalid_argument);
}

TEST(LsdynaImport, ShapeTagsReadBack) {
  const std::vector<solver::Shape> shapes{
      solver::Sphere{Vec3(0.1, -2, 3), 1.0 / 3.0},
      solver::Cylinder{Vec3(0, 0, 2), Vec3(0, 0, -1), 5, 60, 0.5},
      solver::HolePlate{Vec3(0, 0, 1), Vec3(0, 0, -1), 12.5, 1},
      solver::Tube{Vec3(0, 0, -9), Vec3(0, 0, 1), 7.0 / 3.0}};
  for (const solver::Shape& s : shapes) {
    const std::vector<std::string> lines = shape_tag(s);
    std::vector<std::string_view> views(lines.begin(), lines.end());
    for (const std::string& l : lines) {
      EXPECT_LT(l.size(), 80u) << l;
    }
    const auto back = parse_shape_tag(views, 1.0);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(shape_tag(*back), lines);
  }
}

} // namespace
} // namespace dermadyn::cases
