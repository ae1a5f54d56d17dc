cmake_minimum_required(VERSION 3.20)
project(antenna VERSION 0.1.0 LANGUAGES CXX)

# antenna: vibration-controller design toolkit for the Shuttle astro-mast antenna
# of Cranfield Report No. 9203. All dependencies are Debian packages
# (scripts/setup.sh); nothing is downloaded at build time.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ANTENNA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ANTENNA_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" OFF)
option(ANTENNA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ANTENNA_FUZZ "Build the libFuzzer target over the problem loader (clang; implies ANTENNA_SANITIZE)" OFF)
if(ANTENNA_FUZZ)
  set(ANTENNA_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(ANTENNA_SANITIZE)
  # Under AddressSanitizer Eigen stops trusting malloc's alignment and
  # switches to its handmade aligned allocator (an offset byte before each
  # block), while the uninstrumented libceres.a carries copies of Eigen's
  # inline allocation code that use plain malloc; a block allocated by one
  # and freed by the other is a heap-buffer-overflow (seen at -O1, where
  # the inlining differs from -O0). glibc's malloc, and ASan's, return
  # 16-byte-aligned blocks on x86-64, so every translation unit can agree on
  # plain malloc; Eigen asserts the alignment in this Debug build.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.70 REQUIRED)

add_subdirectory(src)

if(ANTENNA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(ANTENNA_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(ANTENNA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
