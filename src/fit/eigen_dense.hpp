#pragma once
/// @file eigen_dense.hpp
/// Eigen's dense module for the fits' dynamic-size matrices. g++ 12 reports Eigen's AVX-512
/// kernels for them as "maybe uninitialized" (a false positive inside avx512fintrin.h;
/// -Wuninitialized in the sanitizer build): silenced for the file that includes this, which
/// must include it before any other header that brings in Eigen.

#if defined(__GNUC__) && !defined(__clang__) // GCC's own warning (clang, the fuzz build, lacks it)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

#include <Eigen/Dense>
