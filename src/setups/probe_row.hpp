#pragma once
/// @file probe_row.hpp
/// A set-up's history columns bound to the members of its typed probe row: each column is
/// declared once (name with unit, member). The probe writes rows through it and the summary
/// and tables read them back by member, never by position.

#include "setups/setup.hpp"

#include <fmt/format.h>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

namespace dermadyn::setups {

/// One history column and the member of `Row` that holds it.
template <class Row> struct RowColumn {
  std::string_view name; ///< with its unit, e.g. "impactor_force_N"
  double Row::*member;
};

/// The columns of one typed probe row, in history order.
template <class Row> class RowLayout {
public:
  explicit RowLayout(std::vector<RowColumn<Row>> columns) : columns_(std::move(columns)) {}

  /// The column names, in order.
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> out;
    out.reserve(columns_.size());
    for (const RowColumn<Row>& c : columns_) {
      out.emplace_back(c.name);
    }
    return out;
  }

  /// `row`'s values in column order.
  [[nodiscard]] std::vector<double> values(const Row& row) const {
    std::vector<double> out;
    out.reserve(columns_.size());
    for (const RowColumn<Row>& c : columns_) {
      out.push_back(row.*c.member);
    }
    return out;
  }

  /// The typed rows of probe rows written by values(); throws std::logic_error on a row of
  /// another length (a probe and summary of different set-ups).
  [[nodiscard]] std::vector<Row> rows(const std::vector<std::vector<double>>& rows) const {
    std::vector<Row> out(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].size() != columns_.size()) {
        throw std::logic_error(fmt::format("probe row {} has {} values, its layout {} columns", i,
                                           rows[i].size(), columns_.size()));
      }
      for (std::size_t j = 0; j < columns_.size(); ++j) {
        out[i].*columns_[j].member = rows[i][j];
      }
    }
    return out;
  }

  /// A Probe with these columns whose values are `sample(solver, history_row)` (a Row).
  template <class Sample> [[nodiscard]] Probe probe(Sample sample) const {
    return {names(), [layout = *this, sample = std::move(sample)](const solver::ExplicitSolver& s,
                                                                  const solver::HistoryRow& row) {
              return layout.values(sample(s, row));
            }};
  }

private:
  std::vector<RowColumn<Row>> columns_;
};

} // namespace dermadyn::setups
