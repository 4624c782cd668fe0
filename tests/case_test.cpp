// Case files end to end: reading with checks, running a set-up, its summary.
#include "cases/case_file.hpp"
#include "cases/case_runner.hpp"
#include "io/material_file.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

namespace dermadyn::cases {
namespace {

std::string data(const char* name) {
  return std::string(DERMADYN_TEST_DATA) + "/" + name;
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("dermadyn_case_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

nlohmann::json run_and_summarise(const std::string& case_yaml, const std::string& name) {
  const auto dir = scratch(name);
  std::filesystem::create_directories(dir);
  const auto file = dir / "case.yaml";
  std::ofstream(file) << case_yaml;
  LoadedCase loaded = load_case(file.string());
  std::ostringstream progress;
  run_case(loaded, dir / "out", 0, progress);
  std::ifstream in(dir / "out" / "summary.json");
  return nlohmann::json::parse(in);
}

TEST(CaseFile, SingleElementErodesAtTheFailureStretch) {
  const nlohmann::json s =
      run_and_summarise(case_yaml(setups::find_setup("single-element"), {}), "se");
  EXPECT_EQ(s["end"], "first_erosion");
  EXPECT_EQ(s["failed"], true); // a flag, as a JSON boolean
  EXPECT_NEAR(s["failure_stretch"].get<double>(), 1.61, 0.002);
  EXPECT_LT(s["energy_balance_error_max"].get<double>(), 0.01);
}

/// A skin-average material file with a size regularisation table, in `dir`.
std::string regularised_skin(const std::filesystem::path& dir, std::vector<double> sizes,
                             std::vector<double> factors) {
  auto p = std::get<material::QlvOgdenDamage>(material::builtin("skin-average")).parameters();
  p.damage.size_regularisation = {std::move(sizes), std::move(factors)};
  std::filesystem::create_directories(dir);
  const auto file = dir / "skin-reg.yaml";
  std::ofstream(file) << io::material_yaml(material::QlvOgdenDamage(p));
  return file.string();
}

TEST(CaseFile, ARegularisedSkinErodesAtItsElementsOwnFailureStretch) {
  // The 1 mm cube: size 1 mm, factor 1.1 -> 1 + 0.61 x 1.1 = 1.671 instead of 1.61.
  const std::string skin = regularised_skin(scratch("se_reg_material"), {0.5, 1.0}, {1.2, 1.1});
  const nlohmann::json s =
      run_and_summarise(case_yaml(setups::find_setup("single-element"),
                                  {{"material", skin}, {"end_stretch", "1.75"}}),
                        "se_reg");
  EXPECT_EQ(s["end"], "first_erosion");
  EXPECT_NEAR(s["failure_stretch"].get<double>(), 1.671, 0.002);
  EXPECT_EQ(s["first_eroded_element"], 1);
  EXPECT_NEAR(s["first_eroded_element_size_mm"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(s["first_eroded_element_erosion_stretch"].get<double>(), 1.671, 1e-12);
}

TEST(CaseFile, TheRegularisationFittedAt3mmPutsTheDogbonesGaugeFailureAtLamF) {
  // scripts/fit_size_regularisation.py --meshes 3 (docs/validation.md): the 3 mm dogbone's
  // eroding element is 1.5868 mm and its gauge fails at 1.577 without the table, at lam_f
  // (1.61) with it. The dogbone's one-point skin runs through the packed kernel.
  const std::string skin = regularised_skin(scratch("db_reg_material"), {1.58675}, {1.05433});
  const nlohmann::json s = run_and_summarise(
      case_yaml(setups::find_setup("dogbone"),
                {{"material", skin}, {"mesh_size_mm", "3"}, {"field_interval_ms", "0"}}),
      "db_reg");
  EXPECT_EQ(s["end"], "first_erosion");
  EXPECT_NEAR(s["failure_stretch"].get<double>(), 1.61, 0.002);
  EXPECT_NEAR(s["first_eroded_element_erosion_stretch"].get<double>(), 1.0 + 0.61 * 1.05433, 1e-4);
}

TEST(CaseFile, LoadUnloadReloadRunsPastTheOldMaximum) {
  const nlohmann::json s = run_and_summarise(
      case_yaml(setups::find_setup("single-element"), {{"path", "load-unload-reload"}}), "lur");
  EXPECT_EQ(s["end"], "first_erosion");
  EXPECT_NEAR(s["failure_stretch"].get<double>(), 1.61, 0.002);
}

TEST(CaseFile, CoarseDogboneFailsWithLittleHourglassEnergy) {
  const nlohmann::json s = run_and_summarise(
      case_yaml(setups::find_setup("dogbone"), {{"mesh_size_mm", "2"}, {"field_interval_ms", "1"}}),
      "db");
  EXPECT_EQ(s["end"], "first_erosion");
  EXPECT_GT(s["failure_stretch"].get<double>(), 1.4);
  EXPECT_LT(s["failure_stretch"].get<double>(), 1.7);
  EXPECT_GT(s["peak_eng_stress_MPa"].get<double>(), 15.0);
  EXPECT_LT(s["hourglass_to_internal"].get<double>(), 0.10);
  EXPECT_LT(s["energy_balance_error_max"].get<double>(), 0.02);
  EXPECT_GT(s["field_frames"].get<int>(), 1);
  const auto out = std::filesystem::temp_directory_path() / "dermadyn_case_db" / "out";
  EXPECT_TRUE(std::filesystem::exists(out / "fields.pvd"));
  EXPECT_TRUE(std::filesystem::exists(out / "fields" / "frame_00000.vtu"));
  EXPECT_TRUE(std::filesystem::exists(out / "history.csv"));
}

TEST(CaseFile, SelectiveSkinAndAdiposeCarryNoHourglassEnergyInAnImpact) {
  // The keys reach the solver per block: a light sphere that cuts the skin at once, skin and
  // adipose fully integrated (no hourglass control), the muscle one-point.
  const std::vector<std::pair<std::string, std::string>> keys{
      {"impactor", "sphere"},
      {"impactor_radius_mm", "8.636"},
      {"impactor_mass_g", "1"},
      {"velocity_m_s", "110"},
      {"mesh_size_mm", "3"},
      {"coarse_size_mm", "6"},
      {"field_interval_ms", "0"},
      {"element_formulation", "selective-reduced"},
      {"formulation_blocks", "skin, adipose"},
      {"far_field_one_point", "none"}};
  const nlohmann::json s =
      run_and_summarise(case_yaml(setups::find_setup("sam-impact"), keys), "sam_selective");
  EXPECT_EQ(s["end"], "first_erosion");
  EXPECT_EQ(s["failed"], true); // a flag, as a JSON boolean
  const nlohmann::json& blocks = s["energy_by_block_mJ"];
  EXPECT_EQ(blocks["skin"]["hourglass"].get<double>(), 0.0);
  EXPECT_EQ(blocks["adipose"]["hourglass"].get<double>(), 0.0);
  EXPECT_GT(blocks["muscle"]["hourglass"].get<double>(), 0.0);
  EXPECT_GT(blocks["skin"]["stress_work"].get<double>(), 0.0);
  EXPECT_LT(s["energy_balance_error_max"].get<double>(), 0.01);
  // When the peak came (a flat face's can be the slap at contact): within the run.
  EXPECT_GE(s["peak_force_time_ms"].get<double>(), 0.0);
  EXPECT_LE(s["peak_force_time_ms"].get<double>(), s["time_ms"].get<double>());
  EXPECT_GT(s["peak_force_N"].get<double>(), 0.0);
}

TEST(CaseFile, SubcycledViolentImpactEndsAsTheSingleStepDoes) {
  // 40 g at 110 m/s on a 3 mm one-point mesh crushes the skin within 40 cycles: without the
  // subcycling's guards (the struck elements' step, the rings around the near contact nodes,
  // the cooldown after an overstep) the step collapsed or an element inverted. With them the
  // skin opens as in the single step's run, and the run says how often it overstepped.
  std::vector<std::pair<std::string, std::string>> keys{{"impactor", "sphere"},
                                                        {"impactor_radius_mm", "8.636"},
                                                        {"impactor_mass_g", "40"},
                                                        {"velocity_m_s", "110"},
                                                        {"mesh_size_mm", "3"},
                                                        {"thickness_size_mm", "0"},
                                                        {"coarse_size_mm", "6"},
                                                        {"field_interval_ms", "0"},
                                                        {"element_formulation", "one-point"},
                                                        {"subcycle_max", "1"}};
  const nlohmann::json single =
      run_and_summarise(case_yaml(setups::find_setup("sam-impact"), keys), "sam_single");
  keys.back().second = "4";
  const nlohmann::json sub =
      run_and_summarise(case_yaml(setups::find_setup("sam-impact"), keys), "sam_subcycled");
  ASSERT_EQ(single["end"], "first_erosion");
  EXPECT_EQ(sub["end"], "first_erosion");
  const double t = single["failure_time_ms"].get<double>();
  EXPECT_NEAR(sub["failure_time_ms"].get<double>(), t, 0.1 * t);
  EXPECT_EQ(single["element_updates"], single["element_updates_every_cycle"]);
  EXPECT_LE(sub["element_updates"].get<long>(), sub["element_updates_every_cycle"].get<long>());
  EXPECT_GT(sub["subcycling_oversteps"].get<long>(), 0); // the cooldown was taken
}

struct BadCase {
  const char* file;
  int line;
  const char* key;
  const char* says;
};

void PrintTo(const BadCase& b, std::ostream* os) {
  *os << b.file;
}

class BadCaseFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadCaseFile, NamesFileLineKeyExpectedAndFound) {
  const BadCase& b = GetParam();
  try {
    (void)load_case(data(b.file));
    FAIL() << b.file << " was accepted";
  } catch (const io::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.line(), b.line) << what;
    EXPECT_EQ(e.key(), b.key) << what;
    EXPECT_NE(what.find(b.says), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadCaseFile,
    ::testing::Values(BadCase{"case_bad_type.yaml", 8, "rate_per_s", "found 'fast'"},
                      BadCase{"case_bad_range.yaml", 12, "time_step_safety", "[0.01, 1]"},
                      BadCase{"case_bad_subcycle.yaml", 21, "subcycle_max", "1 (off), 2 or 4"},
                      BadCase{"case_unknown_key.yaml", 10, "mesh_size", "unknown key"},
                      BadCase{"case_missing_key.yaml", 1, "hourglass_form", "found it missing"},
                      BadCase{"case_bad_setup.yaml", 5, "setup", "one of single-element"},
                      BadCase{"case_bad_material.yaml", 6, "material", "'skin-medium'"},
                      BadCase{"case_bad_order.yaml", 11, "unload_to_stretch", "< end_stretch"},
                      BadCase{"case_bad_material_file.yaml", 6, "poisson_ratio", "(0, 0.5)"},
                      BadCase{"case_duplicate_key.yaml", 24, "path", "first at line 7"},
                      BadCase{"case_two_documents.yaml", 24, "", "one YAML document"},
                      BadCase{"case_empty_value.yaml", 6, "material", "found nothing"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      const std::string file = info.param.file;
      return file.substr(0, file.find('.'));
    });

TEST(CaseFile, NewRefusesUnknownKeysAndBadValues) {
  const setups::Setup& se = setups::find_setup("single-element");
  EXPECT_THROW((void)case_yaml(se, {{"mesh_size_mm", "1"}}), io::InputError);
  EXPECT_THROW((void)case_yaml(se, {{"rate_per_s", "-3"}}), io::InputError);
  EXPECT_NE(case_yaml(se, {{"rate_per_s", "75"}}).find("rate_per_s: 75  #"), std::string::npos);
}

} // namespace
} // namespace dermadyn::cases
