#pragma once
/// @file table_checks.hpp
/// Checks on tables read by io::read_table that need the source line of a row: uniform
/// sampling of a time column, and an error for a value that is not allowed.

#include "io/table_csv.hpp"

#include <cstddef>
#include <string>

namespace dermadyn::io {

/// Relative deviation of a time step from the first step still counted as uniform sampling
/// (CSV values carry about ten significant digits).
inline constexpr double uniform_step_tolerance = 1e-3;

/// The 1-based line of data row `row` of `table` in its file (Table::lines); 0 for a row
/// the table does not have.
[[nodiscard]] int row_line(const Table& table, std::size_t row);

/// The step of `column` (strictly increasing, at least two rows, as io::read_table checks
/// with TableRules::increasing): the mean step, after checking that every step is within
/// uniform_step_tolerance of the first one. InputError naming the file, the line of the
/// first row whose step (from the row before) is off, and the column.
[[nodiscard]] double uniform_step(const Table& table, const std::string& column);

} // namespace dermadyn::io
