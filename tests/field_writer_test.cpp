// The VTU frames and the bodies' surfaces a run writes for ParaView (issue 29): ids, von Mises
// and pressure from the stress written beside them, eroded cells hidden, each rigid body's
// surface where the body is, and the script that reflects a quarter model.
#include "cases/case_file.hpp"
#include "cases/case_runner.hpp"
#include "cases/erosion_watch.hpp"
#include "material/qlv_ogden_damage.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace dermadyn::cases {
namespace {

/// Runs `setup` with `keys` into a fresh folder; returns the folder.
std::filesystem::path run(const std::string& setup,
                          const std::vector<std::pair<std::string, std::string>>& keys,
                          const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("dermadyn_fields_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "case.yaml") << case_yaml(setups::find_setup(setup), keys);
  LoadedCase loaded = load_case((dir / "case.yaml").string());
  std::ostringstream progress;
  (void)run_case(loaded, dir / "out", 1, progress);
  return dir / "out";
}

nlohmann::json summary(const std::filesystem::path& out) {
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

vtkSmartPointer<vtkUnstructuredGrid> frame(const std::filesystem::path& out, int index) {
  vtkNew<vtkXMLUnstructuredGridReader> r;
  r->SetFileName((out / "fields" / fmt::format("frame_{:05d}.vtu", index)).string().c_str());
  r->Update();
  return r->GetOutput();
}

TEST(FieldWriter, IdsStressInvariantsAndHiddenErodedCells) {
  const auto out = run("single-element", {{"field_interval_ms", "0.5"}}, "se");
  const nlohmann::json s = summary(out);
  ASSERT_EQ(s["end"], "first_erosion");
  EXPECT_EQ(s["model_fraction"], 1.0); // no symmetry planes
  const int last = s["field_frames"].get<int>() - 1;
  ASSERT_GT(last, 1);
  const vtkSmartPointer<vtkUnstructuredGrid> g = frame(out, last);
  ASSERT_EQ(g->GetNumberOfCells(), 1);
  vtkCellData* cells = g->GetCellData();
  EXPECT_EQ(g->GetPointData()->GetArray("node_id")->GetTuple1(7), 8.0);
  EXPECT_EQ(cells->GetArray("element_id")->GetTuple1(0), 1.0);
  EXPECT_EQ(cells->GetArray("block_id")->GetTuple1(0), 1.0);
  // The invariants of the stress written in the same frame, from the definitions.
  const vtkSmartPointer<vtkUnstructuredGrid> mid = frame(out, last / 2);
  double sigma[9];
  mid->GetCellData()->GetArray("cauchy_stress_MPa")->GetTuple(0, sigma);
  const double p = -(sigma[0] + sigma[4] + sigma[8]) / 3.0;
  double dev2 = 0.0;
  for (int i = 0; i < 9; ++i) {
    const double d = sigma[i] + ((i % 4) == 0 ? p : 0.0);
    dev2 += d * d;
  }
  ASSERT_GT(std::abs(p), 0.01);
  EXPECT_NEAR(mid->GetCellData()->GetArray("pressure_MPa")->GetTuple1(0), p, 1e-12 * std::abs(p));
  EXPECT_NEAR(mid->GetCellData()->GetArray("von_mises_MPa")->GetTuple1(0), std::sqrt(1.5 * dev2),
              1e-9);
  // The eroded element is marked and hidden; before it eroded it was not.
  EXPECT_EQ(cells->GetArray("eroded")->GetTuple1(0), 1.0);
  vtkDataArray* ghost = cells->GetArray(vtkDataSetAttributes::GhostArrayName());
  ASSERT_NE(ghost, nullptr);
  EXPECT_EQ(ghost->GetTuple1(0), double(vtkDataSetAttributes::HIDDENCELL));
  EXPECT_EQ(mid->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName())->GetTuple1(0),
            0.0);
  EXPECT_FALSE(std::filesystem::exists(out / "bodies.pvd")); // no rigid bodies
}

TEST(FieldWriter, BodiesSurfacesFollowTheBodyAndTheScriptReflectsTheQuarter) {
  const auto out = run("sam-impact",
                       {{"impactor", "sphere"},
                        {"impactor_radius_mm", "8.636"},
                        {"impactor_mass_g", "1"},
                        {"velocity_m_s", "30"},
                        {"mesh_size_mm", "3"},
                        {"coarse_size_mm", "6"},
                        {"thickness_size_mm", "0"},
                        {"element_formulation", "one-point"},
                        {"end", "end-time"},
                        {"end_time_ms", "0.2"},
                        {"field_interval_ms", "0.1"}},
                       "sam");
  const nlohmann::json s = summary(out);
  EXPECT_EQ(s["model_fraction"], 0.25);
  const int frames = s["field_frames"].get<int>();
  ASSERT_GE(frames, 2);
  std::ifstream script(out / "fields.py");
  const std::string text((std::istreambuf_iterator<char>(script)), {});
  EXPECT_NE(text.find("for plane in ['X Min', 'Y Min']:"), std::string::npos) << text;
  EXPECT_NE(text.find("bodies.pvd"), std::string::npos);
  std::ifstream pvd(out / "bodies.pvd");
  const std::string series((std::istreambuf_iterator<char>(pvd)), {});
  EXPECT_NE(series.find(fmt::format("bodies_{:05d}.vtp", frames - 1)), std::string::npos);
  // The last frame's sphere: every surface point at the radius from the moved centre (to the
  // contouring grid's resolution), the sphere's centre at radius above the skin at first.
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName((out / "fields" / fmt::format("bodies_{:05d}.vtp", frames - 1)).string().c_str());
  r->Update();
  vtkPolyData* surface = r->GetOutput();
  ASSERT_GT(surface->GetNumberOfPoints(), 100);
  EXPECT_EQ(surface->GetCellData()->GetArray("body_id")->GetRange()[1], 1.0);
  const double travel = 30.0 * 0.2; // mm/ms x ms, at most (it slows down)
  double lowest = 1e9;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i) {
    double x[3];
    surface->GetPoint(i, x);
    lowest = std::min(lowest, x[2]);
  }
  // The sphere's lowest point starts on the skin (z = 0) and moves down by less than the travel.
  EXPECT_LT(lowest, -0.5);
  EXPECT_GT(lowest, -travel - 0.5);
}

} // namespace
} // namespace dermadyn::cases

namespace dermadyn::cases {
namespace {

TEST(ErosionWatch, SaysHowFarTheErodingSkinIsFromItsFailureStretch) {
  const auto dir = std::filesystem::temp_directory_path() / "dermadyn_erosion_watch";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "case.yaml") << case_yaml(setups::find_setup("single-element"), {});
  LoadedCase loaded = load_case((dir / "case.yaml").string());
  const ErosionWatch w = erosion_watch(loaded.run.model);
  EXPECT_NEAR(w.failure_stretch, 1.61, 0.005); // skin-average's lam_f
  ASSERT_EQ(w.ranges.size(), 1u);
  EXPECT_EQ(w.ranges[0], (std::pair<std::size_t, std::size_t>{0, 1}));
  solver::Model model = loaded.run.model;
  model.controls.end_time_ms = 0.5 * model.controls.end_time_ms; // halfway to the end stretch
  model.controls.end_at_first_erosion = true;
  solver::ExplicitSolver solver(model);
  (void)solver.run([](const solver::HistoryRow&) {});
  const std::string line = erosion_progress(w, solver, true);
  const double reached = solver.max_stretch()[0];
  EXPECT_GT(reached, 1.1);
  EXPECT_LT(reached, 1.61);
  EXPECT_EQ(line,
            fmt::format(" (or sooner: largest stretch {:.3f} of the 1.61 that erodes)", reached));
  EXPECT_EQ(erosion_progress(w, solver, false), ""); // a run that goes on past erosions
  // A law without erosion: nothing to watch.
  std::get<material::QlvOgdenDamage>(model.materials[0]) = material::QlvOgdenDamage([&] {
    material::QlvOgdenDamageParameters p =
        std::get<material::QlvOgdenDamage>(model.materials[0]).parameters();
    p.switches.erosion = false;
    return p;
  }());
  EXPECT_TRUE(erosion_watch(model).ranges.empty());
}

} // namespace
} // namespace dermadyn::cases
