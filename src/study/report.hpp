#pragma once
/// @file report.hpp
/// `dermadyn report DIR`: reads DIR/results.sqlite and writes the study's analyses beside it:
/// cases.csv (every case with its densities and outcome; no timing, so that two runs of a study
/// compare equal), timing.csv, thresholds.csv, injury_response.csv, response_points.csv,
/// munitions.csv (table 13, with each configuration's threshold at the munition's sectional
/// density), literature.csv, and report.md with the tables and the plots that
/// scripts/plot_study.py draws from those files.

#include <filesystem>
#include <string>

namespace dermadyn::study {

struct ReportFiles {
  int cases;
  int thresholds_found; ///< bracketed: fails at the upper velocity, not at the lower
  int below_min;        ///< fails at every velocity run: the threshold is below the range
  int above_max;        ///< fails at none: above the range
  std::filesystem::path markdown;
};

/// Throws std::runtime_error when DIR holds no results store.
ReportFiles write_report(const std::filesystem::path& dir);

} // namespace dermadyn::study
