#pragma once
/// @file size_limit.hpp
/// How large a model may be before anything is allocated for it (issue 30): the generators
/// count their elements and nodes first and refuse a mesh whose solver state would not fit in
/// the memory a run may use, which is 3/4 of the machine's unless the user lifts the limit
/// (`--allow-large`).
///
/// Bytes per element: the slope of the peak resident memory of `dermadyn run` on sam-impact
/// meshes of 52,065 and 90,480 elements (one thread, 2026-12-18, docs/performance.md), nodes
/// and the mesh included: 1,711 bytes for one-point elements and 8,977 for selectively reduced
/// ones (eight material states), rounded up here. A 5.18 M element dogbone (0.05 mm) peaked
/// at 8.93 GiB against 8.71 GiB from 1,800 bytes: 1,900 keeps the estimate above it.

#include <stdexcept>
#include <string>
#include <string_view>

namespace dermadyn::mesh {

inline constexpr double kOnePointElementBytes = 1900.0;
inline constexpr double kSelectiveElementBytes = 9500.0;
/// The process, its libraries and a run's tables: the resident size of a one-element run.
inline constexpr double kBaseBytes = 20.0e6;
inline constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

/// The machine's physical memory, bytes (sysconf; 0 if it cannot be read).
[[nodiscard]] double machine_memory_bytes();

/// The memory a model may need, bytes: 3/4 of the machine's by default; 0 lifts the limit.
[[nodiscard]] double memory_limit_bytes();
/// Sets the limit for the whole process (0: none); the study's worker threads share it.
void set_memory_limit_bytes(double bytes);

/// Keeps the memory a model frees with the process, for the next model of a study, a
/// validation or a fit to reuse. By default glibc hands large blocks back to the kernel, and
/// the next case's first touch of its arrays faults every page in again. In a study of
/// two-cycle cases on the development machine's VM that cost 0.17 s a case, five times the
/// rest of the case; full cases paid less, as glibc raises its threshold after a large free
/// (docs/performance.md). Blocks under 32 MiB (glibc's largest mmap threshold) come from
/// the heap, and free memory at its top is not trimmed below 1 GiB. A block of 32 MiB or more
/// still gets its own mapping, so this holds at most the largest case's smaller arrays past
/// its end. Returns false where the C library is not glibc or refused a setting.
bool keep_freed_memory();

/// A model over the memory limit. An invalid_argument: too large is bad input (exit 2).
class TooLarge : public std::invalid_argument {
public:
  /// `at_least`: the bytes are a lower bound (a generator's count, before the formulation).
  TooLarge(const std::string& what, double elements, double bytes, bool at_least);
  [[nodiscard]] double elements() const { return elements_; }
  [[nodiscard]] double bytes() const { return bytes_; }
  /// "a model of at most 17.6 GiB (3/4 of this machine's 23.4 GiB; --allow-large lifts it)".
  [[nodiscard]] static std::string expected();
  /// "41652 elements, about 0.37 GiB" ("at least" for a lower bound).
  [[nodiscard]] std::string found() const;

private:
  double elements_;
  double bytes_;
  bool at_least_;
};

/// Throws TooLarge when `bytes` (for `elements`) pass the limit; `what` names the model in the
/// message. `at_least`: the bytes are a lower bound of what the run will need.
void check_bytes(std::string_view what, double elements, double bytes, bool at_least);
/// The generators' check: `elements` of `bytes_per_element` and the process's kBaseBytes, a
/// lower bound (check_bytes). Counts are doubles so that a product of divisions cannot
/// overflow before it is checked; `what` names the mesh ("structured grid").
void check_size(std::string_view what, double elements, double bytes_per_element);

} // namespace dermadyn::mesh
