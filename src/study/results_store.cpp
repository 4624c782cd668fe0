#include "study/results_store.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>
#include <stdexcept>
#include <variant>

namespace dermadyn::study {
namespace {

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

/// One column of the cases table and the field of a stored case it holds: the table's
/// schema, the insert and the select are all written from kColumns, so a column is named once.
struct Column {
  using Field = std::variant<std::string& (*)(StoredCase&), double& (*)(StoredCase&),
                             long& (*)(StoredCase&), bool& (*)(StoredCase&)>;
  const char* name;
  Field field;
  bool nullable = false; ///< a real that may be NaN (stored as NULL)
};

// clang-format off
const std::array<Column, 20> kColumns{{
    {"configuration", +[](StoredCase& c) -> std::string& { return c.configuration; }},
    {"mass_g", +[](StoredCase& c) -> double& { return c.mass_g; }},
    {"velocity_m_s", +[](StoredCase& c) -> double& { return c.velocity_m_s; }},
    {"case_yaml", +[](StoredCase& c) -> std::string& { return c.case_yaml; }},
    {"ok", +[](StoredCase& c) -> bool& { return c.result.ok; }},
    {"message", +[](StoredCase& c) -> std::string& { return c.result.message; }},
    {"end_reason", +[](StoredCase& c) -> std::string& { return c.result.end; }},
    {"failed", +[](StoredCase& c) -> bool& { return c.result.failed; }},
    {"max_damage", +[](StoredCase& c) -> double& { return c.result.max_damage; }, true},
    {"failure_time_ms", +[](StoredCase& c) -> double& { return c.result.failure_time_ms; }, true},
    {"max_skin_displacement_mm",
     +[](StoredCase& c) -> double& { return c.result.max_skin_displacement_mm; }, true},
    {"edge_max_stretch", +[](StoredCase& c) -> double& { return c.result.edge_max_stretch; }, true},
    {"peak_force_N", +[](StoredCase& c) -> double& { return c.result.peak_force_N; }, true},
    {"impactor_rebound_m_s",
     +[](StoredCase& c) -> double& { return c.result.impactor_rebound_m_s; }, true},
    {"hourglass_to_internal",
     +[](StoredCase& c) -> double& { return c.result.hourglass_to_internal; }, true},
    {"energy_balance_error",
     +[](StoredCase& c) -> double& { return c.result.energy_balance_error; }, true},
    {"cycles", +[](StoredCase& c) -> long& { return c.result.cycles; }},
    {"elements", +[](StoredCase& c) -> long& { return c.result.elements; }},
    {"wall_s", +[](StoredCase& c) -> double& { return c.result.wall_s; }},
    {"worker", +[](StoredCase& c) -> std::string& { return c.worker; }},
}};
// clang-format on

/// `name TYPE` of a column.
std::string declaration(const Column& c) {
  const char* type = std::holds_alternative<std::string& (*)(StoredCase&)>(c.field) ? "TEXT"
                     : std::holds_alternative<double& (*)(StoredCase&)>(c.field)    ? "REAL"
                                                                                    : "INTEGER";
  return fmt::format("{} {}{}", c.name, type, c.nullable ? "" : " NOT NULL");
}

/// The store's tables: cases (the id, kColumns, when it was stored) and the study definition.
std::string schema() {
  std::vector<std::string> columns{"id TEXT PRIMARY KEY"};
  for (const Column& c : kColumns) {
    columns.push_back(declaration(c));
  }
  columns.emplace_back("finished_utc TEXT NOT NULL");
  return fmt::format("CREATE TABLE IF NOT EXISTS cases (\n  {});\n"
                     "CREATE TABLE IF NOT EXISTS study (\n"
                     "  id INTEGER PRIMARY KEY CHECK (id = 1),\n"
                     "  definition_json TEXT NOT NULL);\n",
                     fmt::join(columns, ",\n  "));
}

/// kColumns' names, comma-separated.
std::string column_names() {
  std::vector<std::string_view> names;
  for (const Column& c : kColumns) {
    names.emplace_back(c.name);
  }
  return fmt::format("{}", fmt::join(names, ", "));
}

/// Binds `c`'s fields to parameters first, first + 1, ... in kColumns' order.
void bind_columns(Statement& q, int first, StoredCase c) {
  int i = first;
  for (const Column& column : kColumns) {
    if (const auto* text = std::get_if<std::string& (*)(StoredCase&)>(&column.field)) {
      q.text(i, (*text)(c));
    } else if (const auto* real = std::get_if<double& (*)(StoredCase&)>(&column.field)) {
      q.real(i, (*real)(c));
    } else if (const auto* integer = std::get_if<long& (*)(StoredCase&)>(&column.field)) {
      q.integer(i, (*integer)(c));
    } else {
      q.integer(i, std::get<bool& (*)(StoredCase&)>(column.field)(c) ? 1 : 0);
    }
    ++i;
  }
}

/// The stored case of a selected row whose kColumns start at result column `first`.
StoredCase read_columns(const Statement& q, int first) {
  StoredCase c;
  int i = first;
  for (const Column& column : kColumns) {
    if (const auto* text = std::get_if<std::string& (*)(StoredCase&)>(&column.field)) {
      (*text)(c) = q.column_text(i);
    } else if (const auto* real = std::get_if<double& (*)(StoredCase&)>(&column.field)) {
      (*real)(c) = q.column_real(i);
    } else if (const auto* integer = std::get_if<long& (*)(StoredCase&)>(&column.field)) {
      (*integer)(c) = q.column_integer(i);
    } else {
      std::get<bool& (*)(StoredCase&)>(column.field)(c) = q.column_integer(i) != 0;
    }
    ++i;
  }
  return c;
}

nlohmann::json to_json(const StudyDefinition& s) {
  nlohmann::json j;
  j["source"] = s.source;
  j["mode"] = s.mode == Mode::matrix ? "matrix" : "threshold";
  j["masses_g"] = s.masses_g;
  j["velocity_min_m_s"] = s.velocity_min_m_s;
  j["velocity_max_m_s"] = s.velocity_max_m_s;
  j["velocity_step_m_s"] = s.velocity_step_m_s;
  j["threshold_tolerance_m_s"] = s.tolerance_m_s;
  j["threshold_search"] = s.search == SearchMethod::secant ? "secant" : "bisection";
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
  // A store written before the secant search has no key: its searches were bisections.
  s.search = j.value("threshold_search", "bisection") == "secant" ? SearchMethod::secant
                                                                  : SearchMethod::bisection;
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
  exec(schema().c_str());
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
  const std::string sql = fmt::format("SELECT id, {} FROM cases", column_names());
  Statement q(db_, sql.c_str(), file_);
  std::map<std::string, StoredCase> out;
  int rc = 0;
  while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) {
    out.emplace(q.column_text(0), read_columns(q, 1));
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
  std::vector<std::string> parameters;
  for (std::size_t i = 1; i <= kColumns.size() + 2; ++i) {
    parameters.push_back(fmt::format("?{}", i));
  }
  const std::string sql = fmt::format("INSERT INTO cases (id, {}, finished_utc) VALUES ({})",
                                      column_names(), fmt::join(parameters, ", "));
  Statement q(db_, sql.c_str(), file_);
  q.text(1, id);
  bind_columns(q, 2, c);
  q.text(int(kColumns.size()) + 2,
         fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::time(nullptr))));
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
