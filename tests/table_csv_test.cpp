// The checked CSV table reader: good files, and every refusal names file, line and column.
#include "io/input_error.hpp"
#include "io/table_csv.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace dermadyn::io {
namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("dermadyn_table_" + name + ".csv");
  std::ofstream(path) << text;
  return path;
}

/// The message of the InputError that reading `text` throws.
std::string refusal(const std::string& name, const std::string& text, const TableRules& rules) {
  try {
    (void)read_table(write(name, text), rules);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TableCsv, ReadsColumnsByNameAndWritesThemBack) {
  const TableRules rules{{"time_ms", "stretch"}, "time_ms", 2};
  const Table t = read_table(write("good", "# comment\ntime_ms,stretch\n0,1\n\n1.5,1.25\n"), rules);
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("stretch")[1], 1.25);
  EXPECT_EQ(t.lines, (std::vector<int>{3, 5})); // the comment and the blank line skipped
  const auto out = std::filesystem::temp_directory_path() / "dermadyn_table_out.csv";
  write_table(out, t.names, t.columns);
  const Table back = read_table(out, rules);
  EXPECT_EQ(back.columns, t.columns);
}

TEST(TableCsv, ReadsASpreadsheetsByteOrderMark) {
  const TableRules rules{{"time_ms", "stretch"}, "time_ms", 2};
  const Table t = read_table(write("bom", "\xEF\xBB\xBFtime_ms,stretch\n0,1\n1,1.25\n"), rules);
  EXPECT_EQ(t.names.front(), "time_ms");
  EXPECT_EQ(t.column("time_ms")[1], 1.0);
}

TEST(TableCsv, RequiredOnlyReadsThoseColumnsBesideText) {
  // A study's cases.csv: the id is text; only the columns asked for are read and kept.
  const std::string text = "id,energy_J_cm2,failed\nbaseline/m1g/v20ms,0.5,0\nb/v40,2,1\n";
  const Table t = read_table(write("text", text), {{"energy_J_cm2", "failed"}, "", 2, true});
  EXPECT_EQ(t.names, (std::vector<std::string>{"energy_J_cm2", "failed"}));
  EXPECT_EQ(t.column("failed"), (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(t.lines, (std::vector<int>{2, 3}));
  // The columns asked for are still checked, and without the flag the text is refused.
  EXPECT_NE(refusal("text2", "id,x\na,b\nc,1\n", {{"x"}, "", 2, true}).find(":2: key 'x'"),
            std::string::npos);
  EXPECT_NE(refusal("text3", text, {{"failed"}, "", 2}).find(":2: key 'id'"), std::string::npos);
}

TEST(TableCsv, RefusesMissingColumnsBadValuesAndNonMonotonicTime) {
  const TableRules rules{{"time_ms", "true_stress_MPa"}, "time_ms", 2};
  EXPECT_NE(refusal("missing", "time_ms,stress\n0,1\n1,2\n", rules)
                .find(":1: key 'true_stress_MPa': expected a column 'true_stress_MPa'"),
            std::string::npos);
  EXPECT_NE(refusal("nan", "time_ms,true_stress_MPa\n0,1\n1,nan\n", rules)
                .find(":3: key 'true_stress_MPa': expected a finite number, found 'nan'"),
            std::string::npos);
  EXPECT_NE(refusal("text", "time_ms,true_stress_MPa\n0,1\n1,abc\n", rules)
                .find(":3: key 'true_stress_MPa'"),
            std::string::npos);
  EXPECT_NE(refusal("back", "time_ms,true_stress_MPa\n0,1\n2,1\n1,1\n", rules)
                .find(":4: key 'time_ms': expected a value above the previous row's 2"),
            std::string::npos);
  EXPECT_NE(refusal("short", "time_ms,true_stress_MPa\n0,1\n1\n", rules).find(":3: key 'row'"),
            std::string::npos);
  EXPECT_NE(refusal("few", "time_ms,true_stress_MPa\n0,1\n", rules)
                .find("expected at least 2 rows, found 1"),
            std::string::npos);
  EXPECT_NE(refusal("empty", "", rules).find("expected a header line"), std::string::npos);
  EXPECT_THROW((void)read_table("/nonexistent/x.csv", rules), InputError);
  EXPECT_NE(refusal("twice", "time_ms,true_stress_MPa,time_ms\n0,1,0\n1,2,1\n", rules)
                .find(":1: key 'time_ms': expected each column name once, found 'time_ms' as "
                      "columns 1 and 3"),
            std::string::npos);
  try {
    (void)read_table(std::filesystem::temp_directory_path(), rules);
    ADD_FAILURE() << "a directory was read as a table";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("found a directory"), std::string::npos) << e.what();
  }
  // A pasted value is cut in the message, with its length.
  const std::string huge(100000, '7');
  const std::string cut = refusal("huge", "time_ms,true_stress_MPa\n0,1\n1,x" + huge + "\n", rules);
  EXPECT_LT(cut.size(), 600u);
  EXPECT_NE(cut.find("(100003 characters)"), std::string::npos) << cut.substr(0, 600);
}

} // namespace
} // namespace dermadyn::io
