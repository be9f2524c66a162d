#pragma once
// The stability kind's computation ("kind": "stability"): the linear stability analysis of
// each point's delayed closed loop (core::point_stability). An analysis is not a trial: a
// stability experiment has no trial count, and its progress counts points analysed.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "bikeofc/spec/spec_kind.hpp"

namespace bikeofc::spec {

/// One linear stability analysis of each point.
struct StabilityComputation {
  /// As specs ("kind") and the store (experiments.kind) spell the kind.
  static constexpr std::string_view kName = "stability";
  bool operator==(const StabilityComputation&) const = default;
};

/// Its spec: no trial count and no object of its own (stability_kind.cpp).
template <>
struct detail::SpecKind<StabilityComputation> {
  static constexpr std::array<std::string_view, 0> kFields{};
  static constexpr const char* kResultsNoun = "analyses";
  static constexpr bool kAnalysesPoints = true;
  /// What the schema says of the kind ("kind"'s description, schemas/experiment.schema.json).
  static constexpr std::string_view kSchemaDescription =
      "the linear stability of the point's delayed closed loop, one analysis per point, no "
      "trials: MODEL.md section 5; `bikeofc results` and `bikeofc plot` show it as a table and a "
      "stability map";
  /// Whether "trials" (its trial count) is required.
  static constexpr bool kHasTrialCount = false;
  static constexpr bool kStoresSummaries = false;
  static std::optional<std::int64_t> read_trials(const ExperimentObject& object);
  static void read_section(const ExperimentObject&, ComputationSection&) {}
  static StabilityComputation computation(const ComputationSection&) { return {}; }
  static std::optional<StabilityComputation> stored(std::optional<std::int64_t> trials_per_point,
                                                    std::string_view spec_json);
  /// One analysis per point; a boundary experiment counts its results so too.
  static std::optional<ResultsCount> results_count(const ExperimentObject& object,
                                                   const ComputationSection& section,
                                                   const std::vector<Axis>& axes,
                                                   std::int64_t point_count);
  static std::int64_t results_total(const StabilityComputation&, std::int64_t points) {
    return points;
  }
  static std::optional<std::int64_t> trials_per_point(const StabilityComputation&) {
    return std::nullopt;
  }
};

}  // namespace bikeofc::spec
