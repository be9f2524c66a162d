#pragma once
// The trials kind's computation ("kind": "trials", the default): closed-loop trials of each
// sweep point.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "bikeofc/spec/spec_kind.hpp"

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

/// Its spec: "trials" is required, "store" may be "summary" (trials_kind.cpp).
template <>
struct detail::SpecKind<TrialsComputation> {
  static constexpr std::array<std::string_view, 0> kFields{};
  static constexpr const char* kResultsNoun = "trials";
  static constexpr bool kAnalysesPoints = false;
  /// What the schema says of the kind ("kind"'s description, schemas/experiment.schema.json).
  static constexpr std::string_view kSchemaDescription = "closed-loop trials, the default";
  /// Whether "trials" (its trial count) is required.
  static constexpr bool kHasTrialCount = true;
  static constexpr bool kStoresSummaries = true;
  static std::optional<std::int64_t> read_trials(const ExperimentObject& object);
  static void read_section(const ExperimentObject&, ComputationSection&) {}
  static TrialsComputation computation(const ComputationSection& section);
  static std::optional<TrialsComputation> stored(std::optional<std::int64_t> trials_per_point,
                                                 std::string_view spec_json);
  static std::optional<ResultsCount> results_count(const ExperimentObject& object,
                                                   const ComputationSection& section,
                                                   const std::vector<Axis>& axes,
                                                   std::int64_t point_count);
  static std::int64_t results_total(const TrialsComputation& trials, std::int64_t points);
  static std::optional<std::int64_t> trials_per_point(const TrialsComputation& trials) {
    return trials.trials_per_point;
  }
};

}  // namespace bikeofc::spec
