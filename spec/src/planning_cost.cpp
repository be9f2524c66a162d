#include "bikeofc/spec/planning_cost.hpp"

#include <algorithm>
#include <limits>

#include "bikeofc/core/point_stability.hpp"

namespace bikeofc::spec {
namespace {

constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();

std::int64_t times(std::int64_t a, std::int64_t b) {
  if (a <= 0 || b <= 0) return 0;
  return a > kMax / b ? kMax : a * b;
}
std::int64_t plus(std::int64_t a, std::int64_t b) { return a > kMax - b ? kMax : a + b; }

PlanningCost threshold_cost(const ThresholdComputation& threshold, std::int64_t point_count) {
  const analysis::ThresholdPrior& prior = threshold.prior;
  const std::int64_t grid =
      times(times(prior.threshold_points, prior.slope_points), prior.lapse_points);
  const std::int64_t edges = threshold.thresholds_per_grid_point();
  const std::int64_t levels = threshold.levels;
  const std::int64_t thresholds = times(point_count / std::max<std::int64_t>(levels, 1), edges);
  const std::int64_t trials = times(thresholds, threshold.trial_budget);
  PlanningCost cost;
  cost.bytes = times(times(times(edges, levels), grid), 3 * 8);
  cost.bytes = plus(cost.bytes, times(thresholds, times(grid, 2 * 8)));
  cost.bytes = plus(cost.bytes, times(grid, 2 * 8));
  cost.bytes = plus(cost.bytes, times(thresholds, plus(times(levels, 8), 1024)));
  cost.bytes = plus(cost.bytes, times(trials, 24));
  const std::int64_t round = std::min(threshold.round_size, threshold.trial_budget);
  cost.evaluations = times(times(times(thresholds, round), levels), grid);
  return cost;
}

PlanningCost boundary_cost(const BoundaryComputation& boundary, std::int64_t point_count) {
  PlanningCost cost;
  cost.bytes = plus(times(point_count, static_cast<std::int64_t>(8 + sizeof(core::PointStability))),
                    times(boundary.plane_points(), 64));
  cost.evaluations = times(point_count, 4);
  return cost;
}

}  // namespace

PlanningCost planning_cost(const Computation& computation, std::int64_t point_count) {
  if (const auto* threshold = std::get_if<ThresholdComputation>(&computation))
    return threshold_cost(*threshold, point_count);
  if (const auto* boundary = std::get_if<BoundaryComputation>(&computation))
    return boundary_cost(*boundary, point_count);
  return {};
}

}  // namespace bikeofc::spec
