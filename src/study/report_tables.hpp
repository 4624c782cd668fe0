#pragma once
/// @file report_tables.hpp
/// Internal to study/: what write_report computes once from the store and hands to the writers
/// of its CSV tables (report.cpp) and of report.md (report_markdown.cpp).

#include "io/output_file.hpp"
#include "study/analysis.hpp"
#include "study/results_store.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace dermadyn::study::report_detail {

struct StudyAnalysis {
  StudyDefinition study;
  std::map<std::string, StoredCase> stored;
  std::vector<CaseRow> rows;
  std::vector<Threshold> thresholds;
  std::vector<InjuryResponse> responses;
  [[nodiscard]] const std::string& name(int k) const {
    return study.configurations[std::size_t(k)].name;
  }
};

/// The source's limit on the skin stretch at the model edge.
constexpr double edge_limit = 1.05;

/// A number for CSV and markdown: empty for NaN.
[[nodiscard]] std::string num(double v, const char* format = "{:.6g}");
/// Opens a file for writing; throws std::runtime_error naming it.
[[nodiscard]] io::OutputFile open(const std::filesystem::path& p);

/// report.md: the tables and the plots of scripts/plot_study.py.
void write_markdown(const std::filesystem::path& dir, const StudyAnalysis& a);
/// risk.yaml and risk.md: the merged risk function (study/risk.hpp), its leave-one-out check
/// and its risk at the munitions of table 13.
void write_risk(const std::filesystem::path& dir, const StudyAnalysis& a);

} // namespace dermadyn::study::report_detail
