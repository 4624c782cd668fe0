// The validation scoreboard's pieces: the source's 1-D tension curve (against the closed form
// and the point driver), the banding of rows, the relaxation rows, a bad case and a failed row
// reported without throwing, and a run stopped on a numerical failure reporting no figures.
#include "cases/case_file.hpp"
#include "cases/case_runner.hpp"
#include "material/material.hpp"
#include "mesh/block_generator.hpp"
#include "point/driver.hpp"
#include "setups/setup.hpp"
#include "study/analysis.hpp"
#include "study/results_store.hpp"
#include "study/study.hpp"
#include "test_support.hpp"
#include "validate/fe_experiments.hpp"
#include "validate/literature.hpp"
#include "validate/point_experiments.hpp"
#include "validate/scoreboard.hpp"
#include "validate/validate.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

namespace dermadyn::validate {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("dermadyn_validate_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(SourceCurve, ElasticWithoutDamageIsTheIncompressibleClosedForm) {
  auto p = test::skin("skin-upper", test::kElastic).parameters();
  for (const auto& [lam, stress] : source_tension_curve(p, 180.0, 500)) {
    EXPECT_NEAR(stress, test::incompressible_uniaxial(p.ogden, lam), 1e-12 * (1.0 + stress));
  }
}

TEST(SourceCurve, MatchesThePointDriverNearIncompressibilityWithQlvAndDamage) {
  // Two independent computations of the same published law: the 3-D law through the point
  // driver at nu = 0.4999 and the 1-D recurrence of the source's formulation.
  for (const char* set : {"skin-average", "skin-upper", "skin-lower"}) {
    const material::QlvOgdenDamage law = test::skin(set, test::kAllOn, 0.4999);
    for (const double rate : {1.0, 180.0}) {
      point::PathOptions o;
      o.rate_per_s = rate;
      o.stretches = {2.5};
      o.steps = 3000;
      const point::PointRun run = point::run(law, o);
      ASSERT_TRUE(run.error.empty()) << run.error;
      const auto curve = source_tension_curve(law.parameters(), rate);
      double worst = 0.0;
      for (const point::PointRow& r : run.rows) {
        if (r.stretch < 1.05) {
          continue;
        }
        // The source curve at the driver's stretch (uniform grid: linear interpolation).
        const double x = (r.stretch - 1.0) / (curve.back().first - 1.0) * (curve.size() - 1);
        const auto i = std::min(static_cast<std::size_t>(x), curve.size() - 2);
        const double s =
            curve[i].second + (x - double(i)) * (curve[i + 1].second - curve[i].second);
        worst = std::max(worst, std::abs(r.true_stress_MPa - s) / std::abs(s));
      }
      EXPECT_LT(worst, 2e-3) << set << " at " << rate << " /s";
    }
  }
}

TEST(Scoreboard, BandsRowsAndCountsDistancesInStandardDeviations) {
  Row r;
  r.experiment_mean = 25.5;
  r.experiment_sd = 5.4;
  r.value = 23.66;
  const Row in = banded(r);
  EXPECT_EQ(in.verdict, Verdict::inside);
  EXPECT_EQ(in.note, "-0.34 SD");
  r.value = 13.51;
  EXPECT_EQ(banded(r).verdict, Verdict::outside);
  r.value = NAN;
  EXPECT_EQ(banded(r).verdict, Verdict::run_failed);
}

TEST(Scoreboard, RelaxationRowsGiveOneRelaxedFractionPerHold) {
  const auto dir = scratch("relaxation");
  const std::vector<Row> rows = relaxation_rows(material::builtin("skin-average"), "avg", dir);
  ASSERT_EQ(rows.size(), 4U);
  for (const Row& r : rows) {
    EXPECT_GT(r.value, 0.3) << r.quantity;
    EXPECT_LT(r.value, 0.95) << r.quantity;
  }
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "relaxation.csv"));
}

TEST(Scoreboard, EveryMaterialGetsItsOwnFolder) {
  EXPECT_EQ(material_labels({"skin-average", "/a/skin.yaml", "/b/skin.yaml", "/c/skin.yml"}),
            (std::vector<std::string>{"skin-average", "skin", "skin-2", "skin-3"}));
}

TEST(Scoreboard, ABadCaseComesBackAsAFailedRunWithTheKey) {
  const RunResult r = run_setup("indentation", {{"mesh_size_mm", "-1"}}, scratch("bad"), 1);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("mesh_size_mm"), std::string::npos) << r.message;
  const RunResult unknown = run_setup("drop-test", {}, scratch("unknown"), 1);
  EXPECT_FALSE(unknown.ok);
  EXPECT_NE(unknown.message.find("drop-test"), std::string::npos) << unknown.message;
}

TEST(Scoreboard, IsWrittenWithARowWhoseRunFailed) {
  const auto dir = scratch("written");
  Scoreboard b;
  b.materials = {"skin-average"};
  Row ok;
  ok.material = "skin-average";
  ok.experiment = "dynamic tension 180 /s";
  ok.quantity = "eng_UTS_MPa";
  ok.experiment_mean = 25.5;
  ok.experiment_sd = 5.4;
  ok.value = 23.66;
  Row failed = ok;
  failed.value = NAN;
  failed.verdict = Verdict::run_failed;
  failed.note = "numerical failure: element 3 inverted | at 0.2 ms";
  b.rows = {banded(ok), failed};
  write_scoreboard(dir, b);
  std::ifstream md(dir / "scoreboard.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_NE(text.str().find("1 of 1 banded rows inside their band; 1 rows whose run failed"),
            std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("run failed | numerical failure: element 3 inverted \\| at 0.2 ms |"),
            std::string::npos)
      << text.str();
  std::ifstream js(dir / "scoreboard.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["rows"][1]["verdict"], "run failed");
  EXPECT_TRUE(j["rows"][1]["value"].is_null());
  EXPECT_EQ(j["rows"][0]["value"], 23.66);
}

TEST(Literature, ThresholdsAtTheLiteraturePointsAsRatios) {
  // A store with a bracket per mass: fails at 100 / 60 / 20 m/s for 1 / 5 / 40 g, not 5 m/s below.
  const auto dir = scratch("literature");
  study::StudyDefinition d;
  d.source = "test";
  d.mode = study::Mode::matrix; // every stored case counts (no bisection path)
  d.masses_g = {1, 5, 40};
  d.configurations = {study::builtin_configuration("baseline")};
  const std::vector<std::pair<double, double>> hi{{1, 100}, {5, 60}, {40, 20}};
  {
    study::ResultsStore store(dir / "results.sqlite");
    store.save_study(d);
    for (const auto& [m, v] : hi) {
      for (const double u : {v - 5.0, v}) {
        study::CaseResult r;
        r.failed = u == v;
        r.max_damage = 0.45;
        const study::CaseSpec c{0, m, u};
        store.commit(study::case_id(d, c), {"baseline", m, u, "setup: sam-impact\n", r, "t0"});
      }
    }
  }
  const std::vector<Row> rows = literature_rows(dir);
  ASSERT_EQ(rows.size(), study::literature_thresholds().size());
  // Bir et al.'s bands at the 12-gauge round's 2.158 g/cm^2: between the 5 and 40 g thresholds.
  const double r = 8.636;
  const double sd = study::sectional_density_g_cm2(5.8, 9.25);
  const double s5 = study::sectional_density_g_cm2(5, r);
  const double s40 = study::sectional_density_g_cm2(40, r);
  ASSERT_GT(sd, s5);
  const double v = 60.0 + std::log(sd / s5) / std::log(s40 / s5) * (20.0 - 60.0);
  const double e = study::energy_density_J_cm2(sd * study::presented_area_cm2(r), v, r);
  EXPECT_NEAR(rows[0].value, e, 1e-12 * e);
  EXPECT_EQ(rows[0].verdict, Verdict::outside);
  EXPECT_NE(rows[0].note.find("ratio"), std::string::npos) << rows[0].note;
  // DiMaio's points: a ratio of energy densities; Jussila's: the range of the model's velocities.
  EXPECT_TRUE(std::isfinite(rows[2].value));
  EXPECT_NE(rows[2].note.find("ratio"), std::string::npos) << rows[2].note;
  EXPECT_NE(rows.back().note.find("20-100 m/s"), std::string::npos) << rows.back().note;
  EXPECT_THROW((void)literature_rows(scratch("empty")), std::runtime_error);
}

TEST(CaseRunner, ARunStoppedOnANumericalFailureWritesNoSetUpFigures) {
  // A one-element muscle block whose corner is driven through the opposite face: the run stops
  // on an inverted element; the set-up's peak must not be reported as a result.
  const auto dir = scratch("numerical");
  std::ofstream(dir / "case.yaml") << cases::case_yaml(setups::find_setup("single-element"), {});
  cases::LoadedCase loaded = cases::load_case((dir / "case.yaml").string());
  solver::Model& m = loaded.run.model;
  m = solver::Model{};
  m.mesh = mesh::block_mesh({tensor::Vec3::Zero(), tensor::Vec3(1, 1, 1), {1, 1, 1}, 0, "block"});
  mesh::NodeSet corner{"corner", {}};
  mesh::NodeSet others{"others", {}};
  for (std::size_t n = 0; n < m.mesh.coordinates_mm.size(); ++n) {
    const bool moved = (m.mesh.coordinates_mm[n] - tensor::Vec3(1, 1, 1)).norm() < 1e-12;
    (moved ? corner : others).nodes.push_back(static_cast<int>(n));
  }
  m.mesh.node_sets = {corner, others};
  m.materials = {material::builtin("muscle")};
  m.fixed = {{"others", {true, true, true}}};
  m.velocities = {{"corner", 0, solver::Curve({{0.0, 0.0}})},
                  {"corner", 1, solver::Curve({{0.0, 0.0}})},
                  {"corner", 2, solver::Curve({{0.0, -600.0}})}};
  m.controls.end_time_ms = 0.05;
  m.controls.element_formulation = solver::ElementFormulation::selective_reduced;
  loaded.run.probe = {};
  loaded.run.probe.values = [](const solver::ExplicitSolver&, const solver::HistoryRow&) {
    return std::vector<double>{};
  };
  loaded.run.summary = [](const std::vector<double>&, const std::vector<std::vector<double>>&) {
    return setups::SummaryEntries{{"peak_force_N", 1234.5}};
  };
  loaded.run.profile.reset();
  loaded.run.tables = nullptr;
  std::ostringstream progress;
  const cases::CaseOutcome o = cases::run_case(loaded, dir / "out", 1, progress);
  ASSERT_EQ(o.end.reason, solver::RunEnd::Reason::failed);
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["end"], "failed");
  EXPECT_EQ(s["results_valid"], false);
  EXPECT_TRUE(s["peak_force_N"].is_null());
  EXPECT_EQ(s["before_failure"]["peak_force_N"], 1234.5);
}

} // namespace
} // namespace dermadyn::validate
