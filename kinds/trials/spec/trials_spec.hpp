#pragma once
// The trials kind's computation ("kind": "trials", the default): closed-loop trials of each
// sweep point.

#include <cstdint>
#include <string_view>
#include <vector>

namespace bikeofc::spec {

/// What a trials experiment stores ("store"): a row per trial, or per point each block of
/// core::kSummaryBlockTrials trials as sufficient statistics (core/trial_summary.hpp), for
/// sweeps whose per-trial rows nobody reads (issue 31).
enum class TrialStore { trials, summary };
/// As specs spell it: "trials", "summary".
const char* store_name(TrialStore store);
const std::vector<std::string_view>& store_names();

/// trials_per_point closed-loop trials of each point (trial noise = f(seed, point, trial)).
struct TrialsComputation {
  /// As specs ("kind") and the store (experiments.kind) spell the kind.
  static constexpr std::string_view kName = "trials";
  std::int64_t trials_per_point = 0;
  TrialStore store = TrialStore::trials;
  bool operator==(const TrialsComputation&) const = default;
};

}  // namespace bikeofc::spec
