#pragma once
// The threshold kind's computation ("kind": "threshold", docs/ADAPTIVE.md): trials too, but
// placed by the experiment itself, round by round, at levels of its stimulus axis.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/analysis/psychometric.hpp"
#include "bikeofc/analysis/threshold_posterior.hpp"
#include "bikeofc/spec/spec_kind.hpp"

namespace bikeofc::spec {

/// Adaptive threshold estimation (the spec's "threshold" object, docs/ADAPTIVE.md): the
/// stimulus axis is the last, fastest axis of the sweep, `levels` points from the range's low
/// end to its high end, and every point of the other axes (a grid point) has one threshold, or
/// two for a window: a falling edge on [low, window_inside] and a rising one on
/// [window_inside, high].
struct ThresholdComputation {
  /// As specs ("kind") and the store (experiments.kind) spell the kind.
  static constexpr std::string_view kName = "threshold";
  std::string stimulus;  // a numeric point parameter
  analysis::StimulusAxis axis;
  std::int64_t levels = 41;
  analysis::PsychometricShape shape;  // its direction is that of a one-sided threshold
  std::optional<double> window_inside;
  std::optional<double> interval_width;  // stop when upper - lower <= this (stimulus units)
  std::int64_t trial_budget = 10'000;    // per threshold
  std::int64_t round_size = 32;          // trials per threshold per round
  double credibility = 0.95;
  analysis::ThresholdPrior prior;
  bool operator==(const ThresholdComputation&) const = default;

  /// Thresholds per grid point: 1, or 2 for a window.
  std::int64_t thresholds_per_grid_point() const { return window_inside ? 2 : 1; }
};

/// A threshold's edge as the store spells it (thresholds.edge, its CHECK list): a one-sided
/// threshold's one edge, or a window's lower (falling) and upper (rising) edge
/// (threshold_edges.hpp).
struct ThresholdEdgeName {
  static constexpr std::string_view kSingle = "single", kLower = "lower", kUpper = "upper";
  static constexpr std::array<std::string_view, 3> kAll{kSingle, kLower, kUpper};
};

/// A threshold's status as the store spells it (thresholds.status, its CHECK list): running
/// until its credible interval is narrow enough (converged) or its trial budget is spent.
struct ThresholdStatus {
  static constexpr std::string_view kRunning = "running", kConverged = "converged",
                                    kBudgetSpent = "budget_spent";
  static constexpr std::array<std::string_view, 3> kAll{kRunning, kConverged, kBudgetSpent};
};

/// Its spec: the "threshold" object (threshold_object.hpp), its stimulus axis, its planning
/// cost (threshold_kind.cpp).
template <>
struct detail::SpecKind<ThresholdComputation> {
  static constexpr std::array<std::string_view, 1> kFields{"threshold"};
  static constexpr const char* kResultsNoun = "trials";
  static constexpr bool kAnalysesPoints = false;
  /// What the schema says of the kind ("kind"'s description, schemas/experiment.schema.json).
  static constexpr std::string_view kSchemaDescription =
      "trials placed adaptively along the stimulus of the \"threshold\" object, one threshold "
      "per point of the other axes: docs/ADAPTIVE.md";
  /// Whether "trials" (its trial count) is required.
  static constexpr bool kHasTrialCount = false;
  /// The JSON Schema of its object ("threshold"), for schemas/experiment.schema.json.
  static nlohmann::json object_schema();
  static constexpr bool kStoresSummaries = false;
  static std::optional<std::int64_t> read_trials(const ExperimentObject& object);
  static void read_section(const ExperimentObject& object, ComputationSection& section);
  static ThresholdComputation computation(const ComputationSection& section);
  static std::optional<ThresholdComputation> stored(std::optional<std::int64_t> trials_per_point,
                                                    std::string_view spec_json);
  static std::optional<ResultsCount> results_count(const ExperimentObject& object,
                                                   const ComputationSection& section,
                                                   const std::vector<Axis>& axes,
                                                   std::int64_t point_count);
  static std::int64_t results_total(const ThresholdComputation& threshold, std::int64_t points);
  static std::optional<std::int64_t> trials_per_point(const ThresholdComputation&) {
    return std::nullopt;
  }
  static bool add_axes(const ExperimentObject& object, const ThresholdComputation& threshold,
                       bool zip, std::vector<Axis>& axes);
  static PlanningCost planning_cost(const ThresholdComputation& threshold,
                                    std::int64_t point_count);
  static PlanningLimitsAt planning_limits_at(const ExperimentObject& object);
};

}  // namespace bikeofc::spec
