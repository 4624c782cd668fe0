#include "mesh/size_limit.hpp"

#include <atomic>
#include <cmath>
#include <fmt/format.h>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace dermadyn::mesh {
namespace {

constexpr double kDefaultShare = 0.75;

/// Negative: not set yet (the default is read from the machine on first use).
std::atomic<double> limit_bytes{-1.0};

std::string describe(double elements, double bytes, bool at_least) {
  return fmt::format("{:.4g} elements, {} {:.3g} GiB", elements, at_least ? "at least" : "about",
                     bytes / kGiB);
}

} // namespace

double machine_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 0.0;
}

double memory_limit_bytes() {
  const double set = limit_bytes.load(std::memory_order_relaxed);
  return set >= 0.0 ? set : kDefaultShare * machine_memory_bytes();
}

void set_memory_limit_bytes(double bytes) {
  limit_bytes.store(std::max(0.0, bytes), std::memory_order_relaxed);
}

bool keep_freed_memory() {
#if defined(__GLIBC__)
  constexpr int kLargestMmapThreshold = 32 * 1024 * 1024; // glibc's DEFAULT_MMAP_THRESHOLD_MAX
  constexpr int kTrimThreshold = 1024 * 1024 * 1024;
  return mallopt(M_MMAP_THRESHOLD, kLargestMmapThreshold) == 1 &&
         mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
#else
  return false;
#endif
}

TooLarge::TooLarge(const std::string& what, double elements, double bytes, bool at_least)
    : std::invalid_argument(what), elements_(elements), bytes_(bytes), at_least_(at_least) {}

std::string TooLarge::expected() {
  const double machine = machine_memory_bytes();
  const double limit = memory_limit_bytes();
  const bool share = std::abs(limit - kDefaultShare * machine) <= 1e-9 * machine;
  return fmt::format("a model of at most {:.3g} GiB ({} {:.3g} GiB of this machine; "
                     "--allow-large lifts the limit)",
                     limit / kGiB, share ? "3/4 of the" : "--memory-limit-gib, of", machine / kGiB);
}

std::string TooLarge::found() const {
  return describe(elements_, bytes_, at_least_);
}

void check_bytes(std::string_view what, double elements, double bytes, bool at_least) {
  const double limit = memory_limit_bytes();
  if (limit > 0.0 && !(bytes <= limit)) {
    throw TooLarge(fmt::format("{}: expected {}, found {}", what, TooLarge::expected(),
                               describe(elements, bytes, at_least)),
                   elements, bytes, at_least);
  }
}

void check_size(std::string_view what, double elements, double bytes_per_element) {
  check_bytes(what, elements, kBaseBytes + elements * bytes_per_element, true);
}

} // namespace dermadyn::mesh
