#include "bikeofc/spec/threshold_edges.hpp"

#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::spec {

std::vector<ThresholdEdge> threshold_edges(const ThresholdComputation& computation) {
  const analysis::StimulusAxis& axis = computation.axis;
  analysis::PsychometricShape shape = computation.shape;
  if (!computation.window_inside) return {{"single", axis, shape, 0}};
  const double inside = *computation.window_inside;
  analysis::PsychometricShape falling = shape, rising = shape;
  falling.direction = analysis::SkidDirection::falling;
  rising.direction = analysis::SkidDirection::rising;
  // Each edge's trial numbers after the other's whole budget: they never share a key.
  return {{"lower", {axis.low, inside, axis.scale}, falling, 0},
          {"upper", {inside, axis.high, axis.scale}, rising, computation.trial_budget}};
}

double threshold_level(const ThresholdComputation& computation, std::int64_t index) {
  const analysis::StimulusAxis& axis = computation.axis;
  return axis.scale == analysis::AxisScale::log
             ? logspace_value(axis.low, axis.high, computation.levels, index)
             : linspace_value(axis.low, axis.high, computation.levels, index);
}

}  // namespace bikeofc::spec
