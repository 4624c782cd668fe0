#pragma once
/// @file chunked_sum.hpp
/// Sums over nodes or elements whose bits do not depend on the thread count, and the size
/// below which a loop runs on one thread.

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace dermadyn::solver {

/// Loops shorter than this run on one thread: below it the fork-join costs more than it saves.
inline constexpr std::ptrdiff_t kParallelMinimum = 512;

/// Terms per chunk of a deterministic parallel sum.
inline constexpr std::ptrdiff_t kSumChunk = 2048;

/// sum_{i < count} of N-component terms: `add(i, sum)` adds term i. Each fixed chunk of
/// kSumChunk terms is summed in index order, then the chunk sums in chunk order, so the bits
/// do not depend on the thread count. `add` may also write entries of its own index.
template <std::size_t N, class Add>
std::array<double, N> chunked_sum(std::ptrdiff_t count, const Add& add) {
  const std::ptrdiff_t chunks = (count + kSumChunk - 1) / kSumChunk;
  std::vector<std::array<double, N>> partial(static_cast<std::size_t>(chunks));
#pragma omp parallel for schedule(static) if (count >= kParallelMinimum)
  for (std::ptrdiff_t k = 0; k < chunks; ++k) {
    std::array<double, N> sum{};
    for (std::ptrdiff_t i = k * kSumChunk; i < std::min(count, (k + 1) * kSumChunk); ++i) {
      add(static_cast<std::size_t>(i), sum);
    }
    partial[static_cast<std::size_t>(k)] = sum;
  }
  std::array<double, N> total{};
  for (const std::array<double, N>& p : partial) {
    for (std::size_t c = 0; c < N; ++c) {
      total[c] += p[c];
    }
  }
  return total;
}

} // namespace dermadyn::solver
