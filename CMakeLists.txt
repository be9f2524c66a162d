cmake_minimum_required(VERSION 3.22)
# C is enabled because idlc generates C sources for the DDS types (docs/DDS.md).
project(bikeofc VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BIKEOFC_NATIVE "Tune for this CPU (-march=native); results then match only builds on the same CPU" OFF)
option(BIKEOFC_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(BIKEOFC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BIKEOFC_BUILD_BENCH "Build the Google Benchmark programs" ON)

# A unity build compiles a target's sources a batch at a time, so that the headers' inline code
# (nlohmann/json, CLI11, Eigen, GoogleTest) is parsed and optimised once per batch rather than
# once per file: cli's result library took 112 s of CPU as 14 files and 19.5 s as one batch.
# The arithmetic is the same (no flag changes, -ffp-contract=off); the golden tests check it.
# Batches of 32, so that each library but core is one batch: cli's `bikeofc` took 54.9 s of CPU
# as two batches of 16 and 39.1 s as one, its result library 35.9 s and 24.5 s, storage 24.2 and
# 19.1, spec 20.1 and 16.5, the coordinator 21.1 and 17.5 (ninja logs of clean builds). Core
# keeps batches of 16 (core/CMakeLists.txt), the tests too (tests/CMakeLists.txt).
# Turn it off for quick rebuilds of one edited file.
option(BIKEOFC_UNITY_BUILD "Compile each target's sources in batches (faster clean builds)" ON)
if(BIKEOFC_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 32)
endif()

option(BIKEOFC_FUZZ "Add the libFuzzer targets of fuzz/ (clang; scripts/sanitize configures build-asan/ with it)" OFF)

include(cmake/CompilerFlags.cmake)
include(cmake/BuildInfo.cmake)
include(kinds/kinds.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(core)
# The runner's parts.
foreach(part analysis spec storage protocol worker coordinator dashboard)
  add_subdirectory(${part})
endforeach()
if(BIKEOFC_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(cli)
add_subdirectory(python)
include(cmake/Packaging.cmake)

if(BIKEOFC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(BIKEOFC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
