#pragma once
/// @file point_csv.hpp
/// CSV output of the material-point driver, units in the column names.

#include "point/driver.hpp"

#include <string>

namespace dermadyn::io {

/// The header line (without newline).
[[nodiscard]] std::string point_csv_header();
/// Writes the rows to `path`. Throws std::runtime_error naming the path if it cannot be
/// written.
void write_point_csv(const std::string& path, const std::vector<point::PointRow>& rows);

} // namespace dermadyn::io
