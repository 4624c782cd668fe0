// Material files: bit-exact round trip of every built-in set and the error paths.
#include "io/material_file.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace dermadyn::io {
namespace {

std::string data(const char* name) {
  return std::string(DERMADYN_TEST_DATA) + "/" + name;
}

std::string temp_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("dermadyn_" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(MaterialFile, EveryBuiltInSetRoundTripsExactly) {
  for (const std::string& name : material::builtin_names()) {
    const material::Material m = material::builtin(name);
    const std::string path = temp_file(name + ".yaml", material_yaml(m));
    const material::Material back = read_material_file(path);
    if (const auto* tissue = std::get_if<material::OgdenProny>(&m)) { // adipose, muscle
      EXPECT_EQ(material_yaml(back), material_yaml(m)) << name;
      const auto& b = std::get<material::OgdenProny>(back).parameters();
      EXPECT_EQ(b.volumetric, material::Volumetric::decoupled);
      EXPECT_EQ(b.ogden.terms.front().mu_MPa, tissue->parameters().ogden.terms.front().mu_MPa);
      continue;
    }
    const auto& a = std::get<material::QlvOgdenDamage>(m).parameters();
    const auto& b = std::get<material::QlvOgdenDamage>(back).parameters();
    EXPECT_EQ(material_yaml(back), material_yaml(m)) << name;
    ASSERT_EQ(a.ogden.terms.size(), b.ogden.terms.size());
    for (std::size_t j = 0; j < a.ogden.terms.size(); ++j) {
      EXPECT_EQ(a.ogden.terms[j].mu_MPa, b.ogden.terms[j].mu_MPa);
      EXPECT_EQ(a.ogden.terms[j].alpha, b.ogden.terms[j].alpha);
    }
    for (std::size_t i = 0; i < a.prony.terms.size(); ++i) {
      EXPECT_EQ(a.prony.terms[i].g, b.prony.terms[i].g);
      EXPECT_EQ(a.prony.terms[i].beta_per_ms, b.prony.terms[i].beta_per_ms);
    }
    EXPECT_EQ(a.damage.d2, b.damage.d2);
    EXPECT_EQ(a.name, b.name);
  }
}

TEST(MaterialFile, ASizeRegularisationRoundTripsExactly) {
  auto p = std::get<material::QlvOgdenDamage>(material::builtin("skin-average")).parameters();
  p.damage.size_regularisation = {{0.4694, 0.8894, 1.5867}, {1.2, 1.1, 1.0543}};
  const material::Material m = material::QlvOgdenDamage(p);
  const std::string text = material_yaml(m);
  EXPECT_NE(text.find("size_regularisation:"), std::string::npos) << text;
  const material::Material back = read_material_file(temp_file("reg.yaml", text));
  EXPECT_EQ(material_yaml(back), text);
  const auto& r = std::get<material::QlvOgdenDamage>(back).parameters().damage.size_regularisation;
  EXPECT_EQ(r.element_size_mm, p.damage.size_regularisation.element_size_mm);
  EXPECT_EQ(r.factor, p.damage.size_regularisation.factor);
  // A table whose sizes do not increase names the key.
  std::string bad = text;
  bad.replace(bad.find("[0.4694, 0.8894"), 15, "[0.8894, 0.4694");
  try {
    (void)read_material_file(temp_file("bad_reg.yaml", bad));
    ADD_FAILURE() << "accepted sizes that do not increase";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "damage.size_regularisation.element_size_mm") << e.what();
  }
}

TEST(MaterialFile, ReadsTheExampleSubTissueAndReferenceSkin) {
  const material::Material lve = read_material_file(data("lve.yaml"));
  EXPECT_EQ(material::law_key(lve), "linear-viscoelastic");
  const auto& p = std::get<material::LinearViscoelastic>(lve).parameters();
  EXPECT_EQ(p.decay_per_ms, 0.1); // 100 1/s
  const material::Material tissue = read_material_file(data("ogden_prony.yaml"));
  EXPECT_EQ(material::law_key(tissue), "ogden-prony");
  const std::string again = temp_file("tissue.yaml", material_yaml(tissue));
  EXPECT_EQ(material_yaml(read_material_file(again)), material_yaml(tissue));
}

/// The error of reading `file`, which must fail.
InputError error_of(const std::string& file) {
  try {
    (void)read_material_file(file);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << file << " was accepted";
  return InputError("", 0, "", "", "");
}

struct BadFile {
  const char* file;
  int line;
  const char* key;
  const char* says;
};

void PrintTo(const BadFile& b, std::ostream* os) {
  *os << b.file;
}

class BadMaterialFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadMaterialFile, NamesFileLineKeyExpectedAndFound) {
  const BadFile& b = GetParam();
  const InputError e = error_of(data(b.file));
  EXPECT_EQ(e.line(), b.line) << e.what();
  EXPECT_EQ(e.key(), b.key) << e.what();
  const std::string what = e.what();
  EXPECT_NE(what.find(b.file), std::string::npos) << what;
  EXPECT_NE(what.find(b.says), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadMaterialFile,
    ::testing::Values(
        BadFile{"bad_syntax.yaml", 7, "", "well-formed YAML"} /* where the parser stops */,
        BadFile{"bad_unknown_key.yaml", 7, "shear_modulus_MPa", "unknown key"},
        BadFile{"bad_poisson.yaml", 6, "poisson_ratio", "(0, 0.5)"},
        BadFile{"bad_prony_sum.yaml", 11, "prony.g", "sum G_i <= 1"},
        BadFile{"bad_type.yaml", 8, "ogden.mu_MPa[0]", "a finite number"},
        BadFile{"bad_mu_alpha.yaml", 8, "ogden.mu_MPa", "sum mu_j a_j > 0"},
        BadFile{"bad_missing_key.yaml", 13, "damage.failure_stretch", "this key to be present"},
        BadFile{"bad_rate.yaml", 12, "prony.beta_per_s[2]", "found -10"},
        BadFile{"bad_law.yaml", 2, "law", "qlv-ogden-damage"},
        BadFile{"bad_duplicate_key.yaml", 10, "ogden.mu_MPa", "again (first at line 8)"},
        BadFile{"bad_ti_missing_term.yaml", 1, "through_thickness", "this key to be present"},
        BadFile{"bad_ti_alpha.yaml", 24, "through_thickness.alpha", "nonzero, found 0"},
        // fuzz/fuzz_material's first finding: yaml-cpp's LoadAll looped on the leading ','.
        BadFile{"fuzz_material_leading_comma.yaml", 1, "", "a mapping of keys to values"}),
    [](const ::testing::TestParamInfo<BadFile>& info) {
      const std::string file = info.param.file;
      return file.substr(0, file.find('.'));
    });

TEST(MaterialFile, UnknownBuiltInAndMissingFile) {
  EXPECT_THROW((void)resolve_material("skin-medium"), InputError);
  EXPECT_THROW((void)resolve_material("/nonexistent/skin.yaml"), InputError);
  EXPECT_EQ(material::name(resolve_material("skin-lower-c")), "skin-lower-c");
}

} // namespace
} // namespace dermadyn::io
