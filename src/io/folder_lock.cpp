#include "io/folder_lock.hpp"

#include "io/input_error.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

namespace dermadyn::io {

FolderLock::FolderLock(const std::filesystem::path& dir, const std::string& file_name,
                       const std::string& holder)
    : fd_(::open((dir / file_name).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
  if (fd_ < 0) {
    throw InputError((dir / file_name).string(), 0, "--out", "a folder dermadyn can write into",
                     std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw InputError(dir.string(), 0, "--out",
                     fmt::format("an output folder no other {} is writing", holder),
                     fmt::format("another dermadyn {} is running in this folder (wait for it, "
                                 "stop it, or give another --out)",
                                 holder));
  }
}

FolderLock::~FolderLock() {
  ::close(fd_); // releases the lock
}

} // namespace dermadyn::io
