#pragma once
/// @file literature.hpp
/// A finished study's thresholds against the literature thresholds of the reference data
/// (Bir et al. 2005, DiMaio et al. 1982, Jussila et al. 2005; the report's literature table):
/// per configuration and literature point, the model's threshold at the point's sectional
/// density and the ratio model / experiment.

#include "validate/scoreboard.hpp"

#include <filesystem>
#include <vector>

namespace dermadyn::validate {

/// Rows from DIR/results.sqlite (a `dermadyn study` folder). Throws std::runtime_error when
/// the folder holds no readable store.
[[nodiscard]] std::vector<Row> literature_rows(const std::filesystem::path& study_dir);

} // namespace dermadyn::validate
