#include "io/run_folder.hpp"

#include "io/input_error.hpp"
#include "io/output_file.hpp"

#include <string_view>
#include <vector>

namespace dermadyn::io {
namespace {

constexpr const char* kListName = ".dermadyn-outputs";

/// What every run writes: cleared also in folders written before the list was kept.
constexpr std::string_view kAlwaysWritten[] = {"summary.json", "history.csv", "fields.pvd",
                                               "fields"};

/// A name the list may hold: one entry directly inside the folder, not the folder's own files.
bool plain_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name != kListName &&
         name != ".dermadyn-run" && name.find('/') == std::string::npos;
}

std::filesystem::path made(std::filesystem::path dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError(dir.string(), 0, "--out", "a folder dermadyn can create or write into",
                     ec ? ec.message() : "not a folder");
  }
  return dir;
}

} // namespace

RunFolder::RunFolder(std::filesystem::path dir)
    : dir_(made(std::move(dir))), lock_(dir_, ".dermadyn-run", "run") {
  // Held: clear what the last run here wrote, its list and the names every run writes.
  const std::filesystem::path list = dir_ / kListName;
  std::vector<std::string> names(std::begin(kAlwaysWritten), std::end(kAlwaysWritten));
  {
    std::ifstream listed(list);
    for (std::string name; std::getline(listed, name);) {
      names.push_back(name);
    }
  }
  for (const std::string& name : names) {
    if (plain_name(name)) {
      std::error_code ignored;
      std::filesystem::remove_all(dir_ / name, ignored);
    }
  }
  list_.open(list, std::ios::trunc);
  check_written(list_, list);
}

void RunFolder::record(const std::string& name) {
  list_ << name << '\n';
  check_written(list_, dir_ / kListName);
}

} // namespace dermadyn::io
