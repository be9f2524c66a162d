#include "threshold/report/threshold_figure.hpp"

#include <algorithm>

#include "bikeofc/spec/threshold_edges.hpp"

namespace bikeofc::cli {

std::vector<ThresholdLevel> threshold_levels(const spec::ThresholdComputation& computation,
                                             std::int64_t grid_point,
                                             const std::vector<storage::PointSummary>& points) {
  std::vector<ThresholdLevel> levels;
  for (std::int64_t level = 0; level < computation.levels; ++level) {
    const auto index = static_cast<std::size_t>(grid_point * computation.levels + level);
    if (index >= points.size() || points[index].trials == 0) continue;
    levels.push_back({level, spec::threshold_level(computation, level), points[index]});
  }
  return levels;
}

std::vector<CurveSample> fitted_curve(const spec::ThresholdComputation& computation,
                                      const storage::StoredThreshold& threshold, int samples) {
  const std::vector<spec::ThresholdEdge> edges = spec::threshold_edges(computation);
  const auto edge = std::find_if(edges.begin(), edges.end(),
                                 [&](const auto& e) { return e.name == threshold.edge; });
  if (edge == edges.end()) return {};
  // The stored threshold is in stimulus units, the model's on u of the edge's range.
  const analysis::PsychometricCurve curve{
      edge->shape, edge->axis.to_unit(threshold.curve_threshold), threshold.curve_slope,
      threshold.curve_lapse, threshold.curve_lapse};
  std::vector<CurveSample> curve_samples;
  curve_samples.reserve(static_cast<std::size_t>(samples) + 1);
  for (int i = 0; i <= samples; ++i) {
    const double u = static_cast<double>(i) / samples;
    curve_samples.push_back({edge->axis.from_unit(u), curve.skid_probability(u)});
  }
  return curve_samples;
}

}  // namespace bikeofc::cli
