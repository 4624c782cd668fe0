#pragma once
/// @file cache_aligned.hpp
/// An allocator whose storage starts a 64-byte cache line. A std::vector<double> from the
/// default allocator starts 16 bytes into a line (glibc's large blocks), so every batch of
/// kLanes interleaved doubles in it would straddle two lines; with this one a group that
/// starts at a multiple of kLanes doubles loads and stores whole lines.

#include <cstddef>
#include <new>

namespace dermadyn::tensor {

inline constexpr std::size_t kCacheLineBytes = 64;

/// A std::vector<T> allocator whose every block starts a kCacheLineBytes line.
template <class T> struct CacheAligned {
  using value_type = T;

  CacheAligned() = default;
  template <class U> constexpr explicit CacheAligned(const CacheAligned<U>& /*other*/) noexcept {}

  [[nodiscard]] T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{kCacheLineBytes}));
  }
  void deallocate(T* p, std::size_t /*n*/) noexcept {
    ::operator delete (p, std::align_val_t{kCacheLineBytes});
  }
  template <class U> bool operator==(const CacheAligned<U>& /*other*/) const noexcept {
    return true;
  }
};

} // namespace dermadyn::tensor
