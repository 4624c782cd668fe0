cmake_minimum_required(VERSION 3.25)
project(dermadyn VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Explicit FE prediction of open skin injury from ballistic blunt impact")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(DERMADYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DERMADYN_BENCH "Build the Google Benchmark programs in bench/" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Werror)
# The code never reads errno: let sqrt and friends compile to single instructions.
add_compile_options(-fno-math-errno)
# The packed kernels (tensor/lanes.hpp) are plain loops over lanes: FP exceptions never trap,
# so the vectoriser may evaluate both sides of a select. The compiler contracts no multiply-add
# into FMA in our code (Eigen's own kernels still use FMA where the instruction set has it, so
# builds for different instruction sets may differ in the last bits; one build gives the same
# bits on any thread count). DERMADYN_NATIVE=OFF: the portable x86-64 build, e.g. for a
# cluster of mixed machines.
add_compile_options(-fno-trapping-math -ffp-contract=off)
option(DERMADYN_NATIVE "Compile for this machine's instruction set (AVX2 / AVX-512 for the packed kernels)" ON)
if(DERMADYN_NATIVE)
  add_compile_options(-march=native)
endif()
if(DERMADYN_SANITIZE)
  # ASan instrumentation makes GCC 12 report -Wmaybe-uninitialized falsely (std::variant
  # holding a std::string in setups/case_keys.cpp); the optimised build keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()
option(DERMADYN_FUZZ "ASan + UBSan with clang, and the libFuzzer harnesses of fuzz/" OFF)
if(DERMADYN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DERMADYN_FUZZ needs clang (libFuzzer): cmake --preset sanitize")
  endif()
  # C++ only: the user material's Fortran (gfortran) knows neither clang's flags nor its runtime.
  # GCC's `#pragma GCC ivdep` (the packed kernels) is GCC's own: clang ignores it.
  add_compile_options(
    "$<$<COMPILE_LANGUAGE:CXX>:-fsanitize=address,undefined;-fno-omit-frame-pointer>"
    "$<$<COMPILE_LANGUAGE:CXX>:-fno-sanitize-recover=all;-Wno-unknown-pragmas>")
  add_link_options(-fsanitize=address,undefined)
endif()
# The libraries whose code the fuzz harnesses exercise (the readers) carry libFuzzer's coverage
# instrumentation; the solver and the laws do not, so that the tests of the same build run at
# ASan's speed (coverage everywhere made the ASan test set 1.8x slower).
function(dermadyn_fuzz_coverage target)
  if(DERMADYN_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED)
find_package(NLopt REQUIRED)

add_subdirectory(src/tensor)
add_subdirectory(src/material)
add_subdirectory(src/point)
add_subdirectory(src/mesh)
add_subdirectory(src/solver)
add_subdirectory(src/setups)
add_subdirectory(src/io)
add_subdirectory(src/cases)
add_subdirectory(src/data)
add_subdirectory(src/fit)
add_subdirectory(src/calibrate)
add_subdirectory(src/study)
add_subdirectory(src/validate)
add_subdirectory(apps)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(lsdyna)
  add_subdirectory(tests)
endif()
if(DERMADYN_FUZZ)
  add_subdirectory(fuzz)
endif()
if(DERMADYN_BENCH AND NOT DERMADYN_SANITIZE AND NOT DERMADYN_FUZZ)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
