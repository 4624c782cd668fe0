// The typed set-up values: key tables (each key declared once, read into its member), probe row
// layouts (columns by member), and the common keys' defaults taken from the solver's controls.

#include "setups/key_table.hpp"
#include "setups/probe_row.hpp"
#include "setups/setup.hpp"

#include <gtest/gtest.h>
#include <set>

namespace dermadyn::setups {
namespace {

struct Values {
  double rate_per_s = 0.0;
  long screws = 0;
  bool held = false;
  std::string variant;
};

KeyTable<Values> table() {
  return KeyTable<Values>({
      {{"rate_per_s", KeyKind::number, "180", "1/s", "rate", 0.0, 1e5}, &Values::rate_per_s},
      {{"screws", KeyKind::integer, "22", "-", "screws", 0, 100}, &Values::screws},
      {{"held", KeyKind::boolean, "false", "-", "held"}, &Values::held},
      {{"variant", KeyKind::choice, "a", "-", "variant", 0, 0, "a|b"}, &Values::variant},
  });
}

TEST(KeyTable, ReadsEachKeyIntoItsMember) {
  CaseValues v;
  v.set("rate_per_s", 1.5);
  v.set("screws", 7L);
  v.set("held", true);
  v.set("variant", std::string("b"));
  const Values k = table().read(v);
  EXPECT_EQ(k.rate_per_s, 1.5);
  EXPECT_EQ(k.screws, 7);
  EXPECT_TRUE(k.held);
  EXPECT_EQ(k.variant, "b");
  const std::vector<CaseKey> keys = table().keys();
  ASSERT_EQ(keys.size(), 4U);
  EXPECT_EQ(keys[0].key, "rate_per_s");
  EXPECT_EQ(keys[3].key, "variant");
}

TEST(KeyTable, RefusesAKindThatDoesNotFitItsMember) {
  EXPECT_THROW(BoundKey<Values>({"rate_per_s", KeyKind::integer, "1", "-", "rate", 0, 9},
                                &Values::rate_per_s),
               std::logic_error);
  EXPECT_THROW(
      BoundKey<Values>({"variant", KeyKind::number, "1", "-", "variant", 0, 9}, &Values::variant),
      std::logic_error);
}

TEST(KeyTable, AKeyNotInTheCaseIsAnError) {
  CaseValues v;
  v.set("rate_per_s", 1.5);
  EXPECT_THROW((void)table().read(v), std::out_of_range);
}

struct Row {
  double force_N, travel_mm;
};

TEST(RowLayout, WritesAndReadsRowsByMember) {
  const RowLayout<Row> layout({{"force_N", &Row::force_N}, {"travel_mm", &Row::travel_mm}});
  EXPECT_EQ(layout.names(), (std::vector<std::string>{"force_N", "travel_mm"}));
  EXPECT_EQ(layout.values(Row{3.0, 4.0}), (std::vector<double>{3.0, 4.0}));
  const std::vector<Row> rows = layout.rows({{1.0, 2.0}, {5.0, 6.0}});
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(rows[1].force_N, 5.0);
  EXPECT_EQ(rows[1].travel_mm, 6.0);
  EXPECT_THROW((void)layout.rows({{1.0, 2.0, 3.0}}), std::logic_error);
}

/// The checked values of every key's default.
CaseValues defaults_of(const Setup& setup) {
  CaseValues v;
  for (const CaseKey& k : all_keys(setup)) {
    if (k.kind == KeyKind::material) {
      continue;
    }
    const auto parsed = parse_value(k, std::string(k.default_value));
    EXPECT_TRUE(std::holds_alternative<CaseValue>(parsed)) << setup.name << ": " << k.key;
    if (const auto* value = std::get_if<CaseValue>(&parsed)) {
      v.set(std::string(k.key), *value);
    }
  }
  return v;
}

TEST(Setups, EveryKeyNameIsDeclaredOnce) {
  for (const setups::Setup& s : setups()) {
    std::set<std::string_view> seen;
    for (const CaseKey& k : all_keys(s)) {
      EXPECT_TRUE(seen.insert(k.key).second) << s.name << ": " << k.key;
    }
  }
}

TEST(Setups, TheCommonKeysDefaultsAreTheCaseControls) {
  const solver::Controls expected = case_controls();
  EXPECT_TRUE(expected.end_at_first_erosion);            // a case ends at the first open wound
  EXPECT_FALSE(solver::Controls{}.end_at_first_erosion); // a deck runs on, as LS-DYNA does
  for (const setups::Setup& s : setups()) {
    solver::Model model;
    apply_common_keys(defaults_of(s), model);
    const solver::Controls& c = model.controls;
    EXPECT_EQ(c.time_step_safety, expected.time_step_safety) << s.name;
    EXPECT_EQ(c.hourglass_coefficient, expected.hourglass_coefficient) << s.name;
    EXPECT_EQ(c.bulk_viscosity_linear, expected.bulk_viscosity_linear) << s.name;
    EXPECT_EQ(c.bulk_viscosity_quadratic, expected.bulk_viscosity_quadratic) << s.name;
    EXPECT_EQ(c.history_interval_ms, expected.history_interval_ms) << s.name;
    EXPECT_EQ(c.end_at_first_erosion, expected.end_at_first_erosion) << s.name;
    EXPECT_TRUE(c.formulation_blocks.empty()) << s.name;
    bool own_form = false; // a set-up's own defaults of the common keys, stated with it
    for (const auto& [key, value] : s.common_defaults) {
      own_form = own_form || key == "hourglass_form" || key == "element_formulation";
    }
    if (!own_form) {
      EXPECT_EQ(c.hourglass_form, expected.hourglass_form) << s.name;
      EXPECT_EQ(c.element_formulation, expected.element_formulation) << s.name;
    }
  }
}

TEST(Setups, TheCommonKeysAreReadTyped) {
  CaseValues v = defaults_of(setups().front());
  v.set("field_interval_ms", 0.5);
  v.set("hourglass_form", std::string("stiffness"));
  const CommonKeys k = common_keys(v);
  EXPECT_EQ(k.field_interval_ms, 0.5);
  EXPECT_EQ(k.hourglass_form, "stiffness");
  solver::Model model;
  apply_common_keys(v, model);
  EXPECT_EQ(model.controls.hourglass_form, solver::HourglassForm::stiffness);
}

} // namespace
} // namespace dermadyn::setups
