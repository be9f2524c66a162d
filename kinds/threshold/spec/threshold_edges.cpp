#include "bikeofc/spec/threshold_edges.hpp"

#include <stdexcept>

#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::spec {

std::vector<ThresholdEdge> threshold_edges(const ThresholdComputation& computation) {
  const analysis::StimulusAxis& axis = computation.axis;
  analysis::PsychometricShape shape = computation.shape;
  if (!computation.window_inside)
    return {{std::string(ThresholdEdgeName::kSingle), axis, shape, 0}};
  const double inside = *computation.window_inside;
  analysis::PsychometricShape falling = shape, rising = shape;
  falling.direction = analysis::SkidDirection::falling;
  rising.direction = analysis::SkidDirection::rising;
  // Each edge's trial numbers after the other's whole budget: they never share a key.
  return {{std::string(ThresholdEdgeName::kLower), {axis.low, inside, axis.scale}, falling, 0},
          {std::string(ThresholdEdgeName::kUpper),
           {inside, axis.high, axis.scale},
           rising,
           computation.trial_budget}};
}

const char* threshold_range_side(const ThresholdComputation& computation,
                                 const std::string& edge_name, double interval_low,
                                 double interval_high) {
  for (const ThresholdEdge& edge : threshold_edges(computation)) {
    if (edge.name != edge_name) continue;
    const double cell = 1.0 / static_cast<double>(computation.prior.threshold_points);
    const bool low_end = edge.axis.to_unit(interval_low) < cell;
    const bool high_end = edge.axis.to_unit(interval_high) > 1.0 - cell;
    if (low_end && !high_end) return "below";
    if (high_end && !low_end) return "above";
    return "inside";
  }
  throw std::invalid_argument("threshold_range_side: no edge \"" + edge_name + "\"");
}

double threshold_level(const ThresholdComputation& computation, std::int64_t index) {
  const analysis::StimulusAxis& axis = computation.axis;
  return axis.scale == analysis::AxisScale::log
             ? logspace_value(axis.low, axis.high, computation.levels, index)
             : linspace_value(axis.low, axis.high, computation.levels, index);
}

}  // namespace bikeofc::spec
