#pragma once
/// @file output_file.hpp
/// Checked output: a file is written whole or not at all, and a write the system refuses (a
/// full disk, a file-size limit, a folder removed under the run) is an error naming the path,
/// never a "wrote" over an empty or truncated file.

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dermadyn::io {

/// A write that failed: the message names the path and the system's reason.
class OutputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Writes `text` to `path` whole: to `path` + ".part", flushed, closed and checked, then
/// renamed over `path`, so a reader (or a rerun) never meets half a file. On failure the
/// partial file is removed and OutputError is thrown; an older `path` stays as it was.
void write_file(const std::filesystem::path& path, std::string_view text);

/// Throws OutputError naming `path` if `out` has failed; `out` is flushed first.
void check_written(std::ostream& out, const std::filesystem::path& path);

/// A file built in memory (an output string stream) and written whole by `commit`
/// (write_file); nothing is written if it is never committed.
///
///   OutputFile t(dir / "thresholds.csv");
///   t << "mass_g,threshold_m_s\n" << ...;
///   t.commit();
class OutputFile : public std::ostringstream {
public:
  explicit OutputFile(std::filesystem::path path) : path_(std::move(path)) {}

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  void commit() const { write_file(path_, str()); }

private:
  std::filesystem::path path_;
};

} // namespace dermadyn::io
