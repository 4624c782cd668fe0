#include "study/results_store.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>
#include <stdexcept>

namespace dermadyn::study {
namespace {

constexpr const char* schema = R"sql(
CREATE TABLE IF NOT EXISTS cases (
  id TEXT PRIMARY KEY,
  configuration TEXT NOT NULL,
  mass_g REAL NOT NULL,
  velocity_m_s REAL NOT NULL,
  case_yaml TEXT NOT NULL,
  ok INTEGER NOT NULL,
  message TEXT NOT NULL,
  end_reason TEXT NOT NULL,
  failed INTEGER NOT NULL,
  max_damage REAL,
  failure_time_ms REAL,
  max_skin_displacement_mm REAL,
  edge_max_stretch REAL,
  peak_force_N REAL,
  impactor_rebound_m_s REAL,
  hourglass_to_internal REAL,
  energy_balance_error REAL,
  cycles INTEGER NOT NULL,
  elements INTEGER NOT NULL,
  wall_s REAL NOT NULL,
  worker TEXT NOT NULL,
  finished_utc TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS study (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  definition_json TEXT NOT NULL);
)sql";

/// A prepared statement, finalised on scope exit.
class Statement {
public:
  Statement(sqlite3* db, const char* sql, const std::filesystem::path& file) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK) {
      throw std::runtime_error(fmt::format("{}: {}", file.string(), sqlite3_errmsg(db)));
    }
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return s_; }
  void text(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.c_str(), int(v.size()), SQLITE_TRANSIENT);
  }
  void real(int i, double v) {
    if (std::isfinite(v)) {
      sqlite3_bind_double(s_, i, v);
    } else {
      sqlite3_bind_null(s_, i);
    }
  }
  void integer(int i, long v) { sqlite3_bind_int64(s_, i, v); }
  std::string column_text(int i) const {
    const auto* t = sqlite3_column_text(s_, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  double column_real(int i) const {
    return sqlite3_column_type(s_, i) == SQLITE_NULL ? NAN : sqlite3_column_double(s_, i);
  }
  long column_integer(int i) const { return long(sqlite3_column_int64(s_, i)); }
  /// Runs a statement that returns no rows; throws with the database's message otherwise.
  void step_done(sqlite3* db, const std::filesystem::path& file) {
    if (sqlite3_step(s_) != SQLITE_DONE) {
      throw std::runtime_error(fmt::format("{}: {}", file.string(), sqlite3_errmsg(db)));
    }
  }

private:
  sqlite3_stmt* s_ = nullptr;
};

nlohmann::json to_json(const StudyDefinition& s) {
  nlohmann::json j;
  j["source"] = s.source;
  j["mode"] = s.mode == Mode::matrix ? "matrix" : "threshold";
  j["masses_g"] = s.masses_g;
  j["velocity_min_m_s"] = s.velocity_min_m_s;
  j["velocity_max_m_s"] = s.velocity_max_m_s;
  j["velocity_step_m_s"] = s.velocity_step_m_s;
  j["threshold_tolerance_m_s"] = s.tolerance_m_s;
  j["case"] = s.case_keys;
  for (const Configuration& c : s.configurations) {
    j["configurations"].push_back(
        {{"name", c.name}, {"keys", c.case_keys}, {"impactor_radius_mm", c.impactor_radius_mm}});
  }
  return j;
}

StudyDefinition from_json(const nlohmann::json& j) {
  StudyDefinition s;
  s.source = j.at("source").get<std::string>();
  s.mode = j.at("mode") == "matrix" ? Mode::matrix : Mode::threshold;
  s.masses_g = j.at("masses_g").get<std::vector<double>>();
  s.velocity_min_m_s = j.at("velocity_min_m_s").get<double>();
  s.velocity_max_m_s = j.at("velocity_max_m_s").get<double>();
  s.velocity_step_m_s = j.at("velocity_step_m_s").get<double>();
  s.tolerance_m_s = j.at("threshold_tolerance_m_s").get<double>();
  s.case_keys = j.at("case").get<std::vector<std::pair<std::string, std::string>>>();
  for (const auto& c : j.at("configurations")) {
    s.configurations.push_back(
        {c.at("name").get<std::string>(),
         c.at("keys").get<std::vector<std::pair<std::string, std::string>>>(),
         c.at("impactor_radius_mm").get<double>(), 0});
  }
  return s;
}

} // namespace

ResultsStore::ResultsStore(const std::filesystem::path& file) : file_(file) {
  if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error(
        fmt::format("{}: cannot open the results store: {}", file.string(), why));
  }
  try {
    prepare();
  } catch (...) { // not a store (or a damaged one): the destructor will not run
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

/// The cases of a damaged store that cannot be read whole: each id the primary key's index
/// still lists, read row by row (a torn page shows as an error or a missing row); "(N rows
/// the index lost)" when the table holds rows the index no longer names.
std::vector<std::string> unreadable_cases(sqlite3* db) {
  // The index holds each id with its row's number: a seek by number then reads only the pages
  // on that row's path, so a torn page names the rows it held, not every row after it.
  std::vector<std::pair<std::string, sqlite3_int64>> ids;
  sqlite3_stmt* q = nullptr;
  if (sqlite3_prepare_v2(db, "SELECT id, rowid FROM cases ORDER BY id", -1, &q, nullptr) ==
      SQLITE_OK) {
    while (sqlite3_step(q) == SQLITE_ROW) {
      const auto* t = sqlite3_column_text(q, 0);
      ids.emplace_back(t ? reinterpret_cast<const char*>(t) : "", sqlite3_column_int64(q, 1));
    }
  }
  sqlite3_finalize(q);
  std::vector<std::string> bad;
  for (const auto& [id, rowid] : ids) {
    sqlite3_stmt* row = nullptr;
    bool whole = false;
    if (sqlite3_prepare_v2(db, "SELECT * FROM cases WHERE rowid = ?", -1, &row, nullptr) ==
        SQLITE_OK) {
      sqlite3_bind_int64(row, 1, rowid);
      whole = sqlite3_step(row) == SQLITE_ROW;
    }
    sqlite3_finalize(row);
    if (!whole) {
      bad.push_back(id);
    }
  }
  sqlite3_stmt* count = nullptr;
  long rows = -1;
  if (sqlite3_prepare_v2(db, "SELECT count(*) FROM cases NOT INDEXED", -1, &count, nullptr) ==
          SQLITE_OK &&
      sqlite3_step(count) == SQLITE_ROW) {
    rows = sqlite3_column_int64(count, 0);
  }
  sqlite3_finalize(count);
  if (rows > long(ids.size())) {
    bad.push_back(fmt::format("({} rows the index lost)", rows - long(ids.size())));
  }
  return bad;
}

void ResultsStore::prepare() {
  sqlite3_busy_timeout(db_, 10000);
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=FULL");
  exec(schema);
  // A torn page (a disk fault, a copy cut short) must not read as cases with every figure 0.
  std::vector<std::string> problems;
  {
    Statement q(db_, "PRAGMA integrity_check", file_);
    while (sqlite3_step(q.get()) == SQLITE_ROW) {
      problems.push_back(q.column_text(0));
    }
  }
  if (problems.empty() || problems.front() != "ok") {
    problems.resize(std::min<std::size_t>(problems.size(), 3)); // the first few say enough
    std::vector<std::string> bad = unreadable_cases(db_);
    const std::size_t named = bad.size();
    if (bad.size() > 10) {
      bad.resize(10);
      bad.push_back(fmt::format("and {} more", named - 10));
    }
    throw std::runtime_error(fmt::format(
        "{}: the results store is damaged (SQLite integrity check: {}); {}; restore it from a "
        "copy, or run the study into a new folder (each case's own folder under cases/ keeps "
        "its summary.json)",
        file_.string(),
        problems.empty() ? "no answer" : fmt::format("{}", fmt::join(problems, "; ")),
        named == 0 ? std::string("every case still reads whole")
                   : fmt::format("cases that do not read whole: {}", fmt::join(bad, ", "))));
  }
}

ResultsStore::~ResultsStore() {
  sqlite3_close(db_);
}

void ResultsStore::exec(const char* sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error(fmt::format("{}: {}", file_.string(), why));
  }
}

std::map<std::string, StoredCase> ResultsStore::cases() const {
  Statement q(db_,
              "SELECT id, configuration, mass_g, velocity_m_s, case_yaml, ok, message, "
              "end_reason, failed, max_damage, failure_time_ms, max_skin_displacement_mm, "
              "edge_max_stretch, peak_force_N, impactor_rebound_m_s, hourglass_to_internal, "
              "energy_balance_error, cycles, elements, wall_s, worker FROM cases",
              file_);
  std::map<std::string, StoredCase> out;
  int rc = 0;
  while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) {
    StoredCase c;
    c.configuration = q.column_text(1);
    c.mass_g = q.column_real(2);
    c.velocity_m_s = q.column_real(3);
    c.case_yaml = q.column_text(4);
    CaseResult& r = c.result;
    r.ok = q.column_integer(5) != 0;
    r.message = q.column_text(6);
    r.end = q.column_text(7);
    r.failed = q.column_integer(8) != 0;
    r.max_damage = q.column_real(9);
    r.failure_time_ms = q.column_real(10);
    r.max_skin_displacement_mm = q.column_real(11);
    r.edge_max_stretch = q.column_real(12);
    r.peak_force_N = q.column_real(13);
    r.impactor_rebound_m_s = q.column_real(14);
    r.hourglass_to_internal = q.column_real(15);
    r.energy_balance_error = q.column_real(16);
    r.cycles = q.column_integer(17);
    r.elements = q.column_integer(18);
    r.wall_s = q.column_real(19);
    c.worker = q.column_text(20);
    out.emplace(q.column_text(0), std::move(c));
  }
  if (rc != SQLITE_DONE) {
    throw std::runtime_error(fmt::format("{}: {}", file_.string(), sqlite3_errmsg(db_)));
  }
  return out;
}

void ResultsStore::commit(const std::string& id, const StoredCase& c) {
  { // a case stored as an error is being run again: its new result replaces it
    Statement retry(db_, "DELETE FROM cases WHERE id = ?1 AND end_reason = ?2", file_);
    retry.text(1, id);
    retry.text(2, kErrorEnd);
    retry.step_done(db_, file_);
  }
  Statement q(db_,
              "INSERT INTO cases VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, "
              "?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22)",
              file_);
  const CaseResult& r = c.result;
  q.text(1, id);
  q.text(2, c.configuration);
  q.real(3, c.mass_g);
  q.real(4, c.velocity_m_s);
  q.text(5, c.case_yaml);
  q.integer(6, r.ok);
  q.text(7, r.message);
  q.text(8, r.end);
  q.integer(9, r.failed);
  q.real(10, r.max_damage);
  q.real(11, r.failure_time_ms);
  q.real(12, r.max_skin_displacement_mm);
  q.real(13, r.edge_max_stretch);
  q.real(14, r.peak_force_N);
  q.real(15, r.impactor_rebound_m_s);
  q.real(16, r.hourglass_to_internal);
  q.real(17, r.energy_balance_error);
  q.integer(18, r.cycles);
  q.integer(19, r.elements);
  q.real(20, r.wall_s);
  q.text(21, c.worker);
  q.text(22, fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::time(nullptr))));
  if (sqlite3_step(q.get()) != SQLITE_DONE) {
    throw std::runtime_error(
        fmt::format("{}: cannot store case {}: {}", file_.string(), id, sqlite3_errmsg(db_)));
  }
}

void ResultsStore::save_study(const StudyDefinition& study) {
  Statement q(db_, "INSERT OR REPLACE INTO study VALUES (1, ?1)", file_);
  q.text(1, to_json(study).dump());
  if (sqlite3_step(q.get()) != SQLITE_DONE) {
    throw std::runtime_error(fmt::format("{}: {}", file_.string(), sqlite3_errmsg(db_)));
  }
}

StudyDefinition ResultsStore::study() const {
  Statement q(db_, "SELECT definition_json FROM study WHERE id = 1", file_);
  if (sqlite3_step(q.get()) != SQLITE_ROW) {
    throw std::runtime_error(
        fmt::format("{}: no study definition (not written by dermadyn study)", file_.string()));
  }
  try {
    return from_json(nlohmann::json::parse(q.column_text(0)));
  } catch (const nlohmann::json::exception& e) { // found by fuzz/fuzz_store
    throw std::runtime_error(fmt::format(
        "{}: the stored study definition is damaged ({}); run the study into a new folder",
        file_.string(), e.what()));
  }
}

} // namespace dermadyn::study
