#include "io/table_csv.hpp"

#include "io/input_error.hpp"
#include "io/output_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace dermadyn::io {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') {
    fields.emplace_back();
  }
  return fields;
}

bool skipped(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

/// The value of field `text` of column `i` on file line `line`: a finite number (NaN for a
/// missing value where `may_be_missing`), above the column's last value where `increasing`.
double field_value(const Table& t, int line, std::size_t i, const std::string& text,
                   bool may_be_missing, bool increasing) {
  if (may_be_missing && (text.empty() || text == "nan" || text == "NaN" || text == "NAN")) {
    return std::nan("");
  }
  double value = 0.0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw InputError(t.path, line, t.names[i], "a finite number", "'" + text + "'");
  }
  if (increasing && !t.columns[i].empty() && !(value > t.columns[i].back())) {
    throw InputError(t.path, line, t.names[i],
                     fmt::format("a value above the previous row's {}", t.columns[i].back()), text);
  }
  return value;
}

} // namespace

const std::vector<double>& Table::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw InputError(path, 1, name, fmt::format("a column '{}'", name),
                     fmt::format("columns {}", fmt::join(names, ", ")));
  }
  return columns[static_cast<std::size_t>(it - names.begin())];
}

bool Table::has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

Table read_table(const std::filesystem::path& path, const TableRules& rules) {
  if (std::filesystem::is_directory(path)) {
    throw InputError(path.string(), 0, "file", "a readable CSV file", "a directory");
  }
  std::ifstream in(path);
  if (!in) {
    throw InputError(path.string(), 0, "file", "a readable CSV file",
                     std::filesystem::exists(path) ? "a file that cannot be read" : "no such file");
  }
  Table t;
  t.path = path.string();
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!skipped(line)) {
      break;
    }
    const auto hash = line.find('#');
    if (hash != std::string::npos) {
      const auto first = line.find_first_not_of(" \t", hash + 1);
      const auto last = line.find_last_not_of(" \t\r");
      t.comments.push_back(
          {first == std::string::npos ? "" : line.substr(first, last - first + 1), number});
    }
  }
  if (skipped(line)) {
    throw InputError(t.path, number, "header", "a header line of column names", "an empty file");
  }
  const int header_line = number;
  // Spreadsheets (Excel's "CSV UTF-8") start the file with a byte-order mark.
  if (header_line == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) {
    line.erase(0, 3);
  }
  t.names = split(line);
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (t.names[i] == t.names[j]) {
        throw InputError(t.path, header_line, t.names[i], "each column name once",
                         fmt::format("'{}' as columns {} and {}", t.names[i], j + 1, i + 1));
      }
    }
  }
  t.columns.assign(t.names.size(), {});
  for (const std::string& name : rules.required) {
    if (!t.has(name)) {
      throw InputError(t.path, header_line, name, fmt::format("a column '{}'", name),
                       fmt::format("columns {}", fmt::join(t.names, ", ")));
    }
  }
  std::vector<bool> read(t.names.size(), true);
  std::vector<bool> may_be_missing(t.names.size(), false);
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    may_be_missing[i] = std::find(rules.may_be_missing.begin(), rules.may_be_missing.end(),
                                  t.names[i]) != rules.may_be_missing.end();
  }
  for (std::size_t i = 0; i < t.names.size() && rules.required_only; ++i) {
    read[i] =
        std::find(rules.required.begin(), rules.required.end(), t.names[i]) != rules.required.end();
  }
  while (std::getline(in, line)) {
    ++number;
    if (skipped(line)) {
      continue;
    }
    const std::vector<std::string> fields = split(line);
    if (fields.size() != t.names.size()) {
      throw InputError(t.path, number, "row", fmt::format("{} values", t.names.size()),
                       fmt::format("{}", fields.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (!read[i]) {
        continue;
      }
      t.columns[i].push_back(
          field_value(t, number, i, fields[i], may_be_missing[i], t.names[i] == rules.increasing));
    }
    t.lines.push_back(number);
  }
  if (rules.required_only) {
    Table kept{t.path, {}, {}, std::move(t.lines), std::move(t.comments)};
    for (std::size_t i = 0; i < t.names.size(); ++i) {
      if (read[i]) {
        kept.names.push_back(t.names[i]);
        kept.columns.push_back(std::move(t.columns[i]));
      }
    }
    t = std::move(kept);
  }
  if (t.rows() < rules.min_rows) {
    throw InputError(t.path, number, "rows", fmt::format("at least {} rows", rules.min_rows),
                     fmt::format("{}", t.rows()));
  }
  return t;
}

void write_table(const std::filesystem::path& path, const std::vector<std::string>& names,
                 const std::vector<std::vector<double>>& columns,
                 const std::vector<std::string>& comments) {
  OutputFile out(path);
  for (const std::string& c : comments) {
    out << "# " << c << '\n';
  }
  out << fmt::format("{}\n", fmt::join(names, ","));
  const std::size_t rows = columns.empty() ? 0 : columns[0].size();
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      out << (c ? "," : "") << fmt::format("{:.10g}", columns[c][r]);
    }
    out << '\n';
  }
  out.commit();
}

} // namespace dermadyn::io
