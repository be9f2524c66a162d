#pragma once
// The boundary kind's computation ("kind": "boundary", docs/ADAPTIVE.md): it analyses points as
// a stability experiment does, but only those its trace of the stable region's boundary asks
// for, level by level.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/analysis/boundary_tracing.hpp"
#include "bikeofc/spec/spec_kind.hpp"

namespace bikeofc::spec {

/// Boundary tracing in a plane (the spec's "boundary" object, docs/ADAPTIVE.md): its two
/// parameters are the sweep's last two axes, x then y (fastest), each the finest lattice of
/// the trace (analysis::boundary_lattice_points), so every lattice point is a sweep point and
/// its analysis an ordinary stability row; every point of the other axes (a grid point) has
/// its own boundary. Only the points the trace asks for are analysed.
struct BoundaryComputation {
  /// As specs ("kind") and the store (experiments.kind) spell the kind.
  static constexpr std::string_view kName = "boundary";
  std::string x, y;  // numeric point parameters
  analysis::PlaneRange x_range, y_range;
  analysis::BoundaryTracingSettings settings;
  bool operator==(const BoundaryComputation& other) const {
    return x == other.x && y == other.y && x_range.low == other.x_range.low &&
           x_range.high == other.x_range.high && y_range.low == other.y_range.low &&
           y_range.high == other.y_range.high &&
           settings.coarse_points == other.settings.coarse_points &&
           settings.levels == other.settings.levels;
  }
  /// Sweep points per grid point: the lattice's points, squared.
  std::int64_t plane_points() const {
    const std::int64_t n = analysis::boundary_lattice_points(settings);
    return n * n;
  }
};

/// A traced boundary's status as the store spells it (boundaries.status, its CHECK list):
/// tracing until its finest level is done.
struct BoundaryStatus {
  static constexpr std::string_view kTracing = "tracing", kDone = "done";
  static constexpr std::array<std::string_view, 2> kAll{kTracing, kDone};
};

/// Its spec: the "boundary" object (boundary_object.hpp), its plane's two axes, its planning
/// cost; its results are counted as a stability experiment's (boundary_kind.cpp).
template <>
struct detail::SpecKind<BoundaryComputation> {
  static constexpr std::array<std::string_view, 1> kFields{"boundary"};
  static constexpr const char* kResultsNoun = "analyses";
  static constexpr bool kAnalysesPoints = true;
  /// What the schema says of the kind ("kind"'s description, schemas/experiment.schema.json).
  static constexpr std::string_view kSchemaDescription =
      "the stable region's boundary in the plane of the \"boundary\" object, traced with "
      "stability analyses of only the points near it, one boundary per point of the other "
      "axes: docs/ADAPTIVE.md";
  /// Whether "trials" (its trial count) is required.
  static constexpr bool kHasTrialCount = false;
  /// The JSON Schema of its object ("boundary"), for schemas/experiment.schema.json.
  static nlohmann::json object_schema();
  static constexpr bool kStoresSummaries = false;
  static std::optional<std::int64_t> read_trials(const ExperimentObject& object);
  static void read_section(const ExperimentObject& object, ComputationSection& section);
  static BoundaryComputation computation(const ComputationSection& section);
  static std::optional<BoundaryComputation> stored(std::optional<std::int64_t> trials_per_point,
                                                   std::string_view spec_json);
  static std::optional<ResultsCount> results_count(const ExperimentObject& object,
                                                   const ComputationSection& section,
                                                   const std::vector<Axis>& axes,
                                                   std::int64_t point_count);
  static std::int64_t results_total(const BoundaryComputation&, std::int64_t points) {
    return points;  // at most every lattice point
  }
  static std::optional<std::int64_t> trials_per_point(const BoundaryComputation&) {
    return std::nullopt;
  }
  static bool add_axes(const ExperimentObject& object, const BoundaryComputation& boundary,
                       bool zip, std::vector<Axis>& axes);
  static PlanningCost planning_cost(const BoundaryComputation& boundary, std::int64_t point_count);
  static PlanningLimitsAt planning_limits_at(const ExperimentObject& object);
};

}  // namespace bikeofc::spec
