#pragma once
// Which build computed a result: stored with every trial, since bit-identical results
// across workers hold only between identical builds.

namespace bikeofc::core {

/// The core's semantic version; bump it whenever a trial's numbers can change.
const char* core_version();
/// Compiler, build type and the flags that affect floating-point results.
const char* build_flags();

}  // namespace bikeofc::core
