#pragma once
/// @file results_store.hpp
/// DIR/results.sqlite: one row per finished case (its id, study coordinates, the complete case
/// file it ran, the outcome, the summary metrics, timing and worker), each committed in its own
/// transaction the moment the case ends, so a killed study loses nothing it finished; the id is
/// the primary key, so no case is stored twice. The study definition is kept beside the cases
/// so that `dermadyn report DIR` needs nothing else. One writer: the coordinating process.

#include "study/study.hpp"

#include <filesystem>
#include <map>
#include <string>

struct sqlite3;

namespace dermadyn::study {

struct StoredCase {
  std::string configuration;
  double mass_g;
  double velocity_m_s;
  std::string case_yaml;
  CaseResult result;
  std::string worker;
};

class ResultsStore {
public:
  /// Opens or creates the store; throws std::runtime_error naming the file on any failure.
  explicit ResultsStore(const std::filesystem::path& file);
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  /// Every stored case by id.
  [[nodiscard]] std::map<std::string, StoredCase> cases() const;
  /// Commits one finished case at once (its own transaction).
  void commit(const std::string& id, const StoredCase& c);
  /// Keeps the study definition (the latest run's) for the report.
  void save_study(const StudyDefinition& study);
  /// The saved definition; throws std::runtime_error when the store has none.
  [[nodiscard]] StudyDefinition study() const;

private:
  void exec(const char* sql) const;
  /// The pragmas, the schema and the integrity check of a freshly opened store.
  void prepare();
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

} // namespace dermadyn::study
