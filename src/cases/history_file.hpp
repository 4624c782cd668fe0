#pragma once
/// @file history_file.hpp
/// A run's history.csv: one row per history interval, flushed as it goes (a log read while it
/// grows, kept on a crash). Columns: time, step, cycle, the energy balance, eroded elements,
/// max damage, the reactions of every fixed and driven node set, each rigid body's
/// displacement, velocity and contact force, each contact pair's force and touching nodes
/// (LS-DYNA's RCFORC), then the set-up's probe columns, each name once.

#include "io/run_folder.hpp"
#include "solver/explicit_solver.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace dermadyn::cases {

class HistoryFile {
public:
  /// Opens `folder`/history.csv (recorded in the folder) and writes the header; a probe column
  /// whose name the runner already writes holds the same value and is not written again.
  /// Throws io::OutputError naming the file if it cannot be written.
  HistoryFile(io::RunFolder& folder, const solver::Model& model,
              const std::vector<std::string>& probe_columns);
  /// One row; `probe` holds a value per probe column. Flushed and checked (io::OutputError).
  void write(const solver::HistoryRow& row, const std::vector<double>& probe);

private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::vector<bool> probe_written_;
};

} // namespace dermadyn::cases
