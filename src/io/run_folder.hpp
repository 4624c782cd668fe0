#pragma once
/// @file run_folder.hpp
/// The output folder of one `dermadyn run`: created, held by this run alone (a second run on
/// it is refused while the first lives: a FolderLock on DIR/.dermadyn-run), and cleared of the
/// outputs an earlier run left, so a folder never mixes two runs' files. DIR/.dermadyn-outputs
/// lists what the run wrote, one name a line, for the next run to clear; other files (the
/// case file, the user's notes) are left alone.

#include "io/folder_lock.hpp"

#include <filesystem>
#include <fstream>
#include <string>

namespace dermadyn::io {

class RunFolder {
public:
  /// Throws InputError naming the folder if another process holds it or it cannot be made.
  explicit RunFolder(std::filesystem::path dir);

  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  /// Notes an output (a file or folder name inside the folder) for the next run to clear.
  /// Throws OutputError when the list cannot be written.
  void record(const std::string& name);

private:
  std::filesystem::path dir_;
  FolderLock lock_;
  std::ofstream list_;
};

} // namespace dermadyn::io
