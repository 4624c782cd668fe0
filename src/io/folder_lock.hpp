#pragma once
/// @file folder_lock.hpp
/// An output folder held by one process: an flock(2) on a file inside it, taken without
/// waiting and released when the process ends, however it ends (a SIGKILL included).

#include <filesystem>
#include <string>

namespace dermadyn::io {

class FolderLock {
public:
  /// Locks DIR/FILE_NAME. Throws InputError (key --out) naming the folder when another
  /// process holds it: "another dermadyn HOLDER is running in this folder".
  FolderLock(const std::filesystem::path& dir, const std::string& file_name,
             const std::string& holder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

private:
  int fd_;
};

} // namespace dermadyn::io
