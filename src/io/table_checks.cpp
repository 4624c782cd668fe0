#include "io/table_checks.hpp"

#include "io/input_error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace dermadyn::io {

int row_line(const Table& table, std::size_t row) {
  return row < table.lines.size() ? table.lines[row] : 0;
}

double uniform_step(const Table& table, const std::string& column) {
  const std::vector<double>& t = table.column(column);
  const double first = t[1] - t[0];
  for (std::size_t i = 2; i < t.size(); ++i) {
    const double step = t[i] - t[i - 1];
    if (std::abs(step - first) > uniform_step_tolerance * first) {
      throw InputError(table.path, row_line(table, i), column,
                       fmt::format("uniform sampling at the first step {:g} (a solver history: "
                                   "dermadyn data filter --resample-ms STEP)",
                                   first),
                       fmt::format("a step of {:g}", step));
    }
  }
  return (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

} // namespace dermadyn::io
