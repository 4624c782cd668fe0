#include "io/output_file.hpp"

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <system_error>

namespace dermadyn::io {
namespace {

std::string reason() {
  return errno != 0 ? std::strerror(errno) : "the write did not complete";
}

} // namespace

void write_file(const std::filesystem::path& path, std::string_view text) {
  const std::filesystem::path part = path.string() + ".part";
  errno = 0;
  std::ofstream f(part, std::ios::binary | std::ios::trunc);
  if (f) {
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    f.flush();
    f.close();
  }
  if (f.fail()) {
    const std::string why = reason();
    std::error_code ignored;
    std::filesystem::remove(part, ignored);
    throw OutputError(fmt::format("{}: cannot write ({})", path.string(), why));
  }
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(part, ignored);
    throw OutputError(fmt::format("{}: cannot write ({})", path.string(), ec.message()));
  }
}

void check_written(std::ostream& out, const std::filesystem::path& path) {
  errno = 0;
  out.flush();
  if (out.fail()) {
    throw OutputError(fmt::format("{}: cannot write ({})", path.string(), reason()));
  }
}

} // namespace dermadyn::io
