// The axes that an adaptive experiment adds to its sweep (experiment_sections.hpp): a
// threshold's stimulus, or a boundary's plane. They come last, after the sweep's own axes, and
// may be neither a sweep axis nor set in "parameters".

#include <tuple>

#include "experiment_sections.hpp"

namespace bikeofc::spec::detail {
namespace {

/// Whether `parameter` is one of `axes`.
bool is_axis(const Parameter* parameter, const std::vector<Axis>& axes) {
  for (const Axis& axis : axes) {
    if (axis.parameter == parameter) return true;
  }
  return false;
}

/// A threshold's stimulus is the last axis, its levels evenly spaced on the range's scale.
bool add_threshold_axis(const ExperimentObject& object, const ThresholdComputation& threshold,
                        bool zip, std::vector<Axis>& axes) {
  const Parameter* stimulus = find_point_parameter(threshold.stimulus);
  const std::string stimulus_pointer = pointer_child(object.at("threshold"), "stimulus");
  bool stimulus_ok = true;
  if (object.sets_parameter(threshold.stimulus)) {
    object.errors.add(stimulus_pointer, "stimulus " + threshold.stimulus +
                                            " is also set in /parameters; the threshold varies it");
    stimulus_ok = false;
  }
  if (is_axis(stimulus, axes)) {
    object.errors.add(stimulus_pointer, "stimulus " + threshold.stimulus +
                                            " is also a sweep axis; the threshold varies it");
    stimulus_ok = false;
  }
  if (zip) {
    object.errors.add(object.at("combine"),
                      "combine = \"zip\": a threshold experiment's other axes form a "
                      "grid, one threshold per grid point");
    stimulus_ok = false;
  }
  if (!stimulus_ok) return false;
  Axis axis;
  axis.parameter = stimulus;
  axis.pointer = pointer_child(object.at("threshold"), "range");
  axis.generator = threshold.axis.scale == analysis::AxisScale::log ? AxisGenerator::logspace
                                                                    : AxisGenerator::linspace;
  axis.first = threshold.axis.low;
  axis.last = threshold.axis.high;
  axis.count = threshold.levels;
  axes.push_back(std::move(axis));
  return true;
}

/// A boundary's plane is the last two axes, x then y, each the trace's finest lattice.
bool add_boundary_axes(const ExperimentObject& object, const BoundaryComputation& boundary,
                       bool zip, std::vector<Axis>& axes) {
  bool plane_ok = true;
  const int lattice = analysis::boundary_lattice_points(boundary.settings);
  for (const auto& [name, range, key] : {std::tuple{boundary.x, boundary.x_range, "x"},
                                         std::tuple{boundary.y, boundary.y_range, "y"}}) {
    const std::string plane_pointer = pointer_child(object.at("boundary"), key);
    const std::string parameter_pointer = pointer_child(plane_pointer, "parameter");
    if (object.sets_parameter(name)) {
      object.errors.add(parameter_pointer,
                        name + " is also set in /parameters; the boundary's plane varies it");
      plane_ok = false;
    }
    const Parameter* parameter = find_point_parameter(name);
    if (is_axis(parameter, axes)) {
      object.errors.add(parameter_pointer,
                        name + " is also a sweep axis; the boundary's plane varies it");
      plane_ok = false;
    }
    Axis axis;
    axis.parameter = parameter;
    axis.pointer = pointer_child(plane_pointer, "range");
    axis.generator = AxisGenerator::linspace;
    axis.first = range.low;
    axis.last = range.high;
    axis.count = lattice;
    axes.push_back(std::move(axis));
  }
  if (zip) {
    object.errors.add(object.at("combine"),
                      "combine = \"zip\": a boundary experiment's other axes form a grid, one "
                      "boundary per grid point");
    plane_ok = false;
  }
  return plane_ok;
}

}  // namespace

bool add_adaptive_axes(const ExperimentObject& object, const ComputationSection& computation,
                       bool zip, std::vector<Axis>& axes) {
  if (computation.threshold) return add_threshold_axis(object, *computation.threshold, zip, axes);
  if (computation.boundary) return add_boundary_axes(object, *computation.boundary, zip, axes);
  return true;
}

}  // namespace bikeofc::spec::detail
