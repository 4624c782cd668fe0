#pragma once
/// @file table_csv.hpp
/// Numeric CSV tables with a header of column names carrying units (`time_ms,stretch,
/// true_stress_MPa`): read with every value checked, written with full precision. Errors are
/// InputError naming the file, the line (1-based, the header is line 1) and the column.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace dermadyn::io {

struct Table {
  std::string path;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns; ///< columns[i] holds the values of names[i]
  std::vector<int> lines;                   ///< the file line (1-based) of each row, for messages
  /// The '#' lines above the header: their text after the '#' (trimmed) and file line.
  std::vector<std::pair<std::string, int>> comments = {};

  /// The column called `name`; InputError naming the file and the columns there are.
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const;
  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
};

struct TableRules {
  std::vector<std::string> required; ///< columns that must be there
  /// A column that must increase strictly from row to row (e.g. "time_ms"); empty for none.
  std::string increasing;
  std::size_t min_rows = 2;
  /// Read and check the required columns only, and keep only them: the others may hold text
  /// (a study's cases.csv, whose first column is the case id).
  bool required_only = false;
  /// Columns whose values may be missing (an empty field, nan or NaN), read as NaN: a tracking
  /// dropout in a raw record.
  std::vector<std::string> may_be_missing = {};
};

/// Reads `path`: a header line, then rows of finite numbers, as many as there are names
/// (with `required_only`, a field of any text in the other columns).
/// Blank lines and lines starting with '#' are skipped (a missing value of a `may_be_missing`
/// column reads as NaN). Throws InputError for an unreadable
/// file, a missing column, a short or long row, a value that is not a finite number (NaN and
/// inf refused), a column that should increase and does not, or too few rows.
[[nodiscard]] Table read_table(const std::filesystem::path& path, const TableRules& rules);

/// Writes the columns (all of one length) under `names`, after `comments`, each a '#' line;
/// std::runtime_error naming the path if it cannot be written.
void write_table(const std::filesystem::path& path, const std::vector<std::string>& names,
                 const std::vector<std::vector<double>>& columns,
                 const std::vector<std::string>& comments = {});

} // namespace dermadyn::io
