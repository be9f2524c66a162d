#pragma once
// Which build computed a result: stored with every trial, since bit-identical results
// across workers hold only between identical builds.

namespace bikeofc::core {

/// The core's semantic version (the project version); bump it whenever a trial's numbers
/// are meant to change.
const char* core_semantic_version();
/// The SHA-256 (first 16 hex digits) of core's sources and headers at build time
/// (cmake/CoreSourceHash.cmake): it changes whenever core's code does, bumped or not.
const char* core_source_hash();
/// What identifies the computing core in every stored result: "<semantic>+<source hash>",
/// e.g. "0.1.0+3f2a9c0d1e4b5a67". Results of two cores are never mixed in one experiment.
const char* core_version();
/// Compiler, build type and the flags that affect floating-point results, and the
/// instruction set the trials run in (trial_lane_width(), batched_trials.hpp), e.g.
/// "GNU-12.2.0 Release -O3 -DNDEBUG -ffp-contract=off, trials in avx512 lanes".
/// @throws std::invalid_argument as trial_lane_width().
const char* build_flags();

}  // namespace bikeofc::core
