// The threshold kind's spec (threshold_spec.hpp): the "threshold" object instead of a trial
// count, the stimulus axis it adds to the sweep, and what planning its rounds costs.

#include <algorithm>
#include <nlohmann/json.hpp>

#include "experiment_sections.hpp"
#include "saturating.hpp"
#include "threshold/spec/threshold_object.hpp"

namespace bikeofc::spec {

using nlohmann::json;
using ThresholdSpec = detail::SpecKind<ThresholdComputation>;

std::optional<std::int64_t> ThresholdSpec::read_trials(const detail::ExperimentObject& object) {
  if (const json* value = object.optional("trials")) {
    object.errors.add(object.at("trials"),
                      "trials = " + detail::show(*value) +
                          ": a threshold experiment places its own trials (leave "
                          "\"trials\" out; threshold.trial_budget bounds them)");
  }
  return std::nullopt;
}

/// "threshold": a threshold experiment estimates thresholds adaptively (docs/ADAPTIVE.md);
/// its object names the stimulus, which becomes the sweep's last axis.
void ThresholdSpec::read_section(const detail::ExperimentObject& object,
                                 detail::ComputationSection& section) {
  if (section.is(ThresholdComputation::kName)) {
    if (const json* value = object.require("threshold")) {
      if (auto threshold =
              detail::parse_threshold(*value, object.at("threshold"), object.errors.list()))
        section.object = std::move(*threshold);
    }
  } else if (object.optional("threshold") != nullptr && object.optional("kind") != nullptr) {
    object.errors.add(object.at("threshold"),
                      "threshold: only a \"kind\": \"threshold\" experiment has one");
  } else if (object.optional("threshold") != nullptr) {
    object.errors.add(object.at("threshold"),
                      "threshold: only a \"kind\": \"threshold\" experiment has one (add "
                      "\"kind\": \"threshold\")");
  }
}

ThresholdComputation ThresholdSpec::computation(const detail::ComputationSection& section) {
  return std::get<ThresholdComputation>(*section.object);
}

std::optional<ThresholdComputation> ThresholdSpec::stored(
    std::optional<std::int64_t> trials_per_point, std::string_view spec_json) {
  if (trials_per_point) return std::nullopt;
  const auto object = detail::stored_object(spec_json, "threshold");
  if (!object) return std::nullopt;
  std::vector<SpecError> errors;
  return detail::parse_threshold(*object, "/threshold", errors);
}

std::optional<detail::ResultsCount> ThresholdSpec::results_count(
    const detail::ExperimentObject& object, const detail::ComputationSection& section,
    const std::vector<detail::Axis>&, std::int64_t point_count) {
  if (!section.object) return std::nullopt;
  const auto& threshold = std::get<ThresholdComputation>(*section.object);
  const std::int64_t total = results_total(threshold, point_count);
  return detail::ResultsCount{
      total,
      std::to_string(point_count / threshold.levels * threshold.thresholds_per_grid_point()) +
          " thresholds x " + std::to_string(threshold.trial_budget) +
          " trials = " + std::to_string(total) + " trials",
      detail::pointer_child(object.at("threshold"), "trial_budget")};
}

/// Each threshold's trial budget.
std::int64_t ThresholdSpec::results_total(const ThresholdComputation& threshold,
                                          std::int64_t points) {
  const std::int64_t thresholds =
      detail::saturating_product(points / threshold.levels, threshold.thresholds_per_grid_point());
  return detail::saturating_product(thresholds, threshold.trial_budget);
}

/// The stimulus is the last axis, its levels evenly spaced on the range's scale.
bool ThresholdSpec::add_axes(const detail::ExperimentObject& object,
                             const ThresholdComputation& threshold, bool zip,
                             std::vector<detail::Axis>& axes) {
  const detail::Parameter* stimulus = detail::find_point_parameter(threshold.stimulus);
  const std::string stimulus_pointer = detail::pointer_child(object.at("threshold"), "stimulus");
  bool stimulus_ok = true;
  if (object.sets_parameter(threshold.stimulus)) {
    object.errors.add(stimulus_pointer, "stimulus " + threshold.stimulus +
                                            " is also set in /parameters; the threshold varies it");
    stimulus_ok = false;
  }
  if (detail::is_axis(stimulus, axes)) {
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
  detail::Axis axis;
  axis.parameter = stimulus;
  axis.pointer = detail::pointer_child(object.at("threshold"), "range");
  axis.generator = threshold.axis.scale == analysis::AxisScale::log
                       ? detail::AxisGenerator::logspace
                       : detail::AxisGenerator::linspace;
  axis.first = threshold.axis.low;
  axis.last = threshold.axis.high;
  axis.count = threshold.levels;
  axes.push_back(std::move(axis));
  return true;
}

/// planning_cost.hpp gives the terms.
PlanningCost ThresholdSpec::planning_cost(const ThresholdComputation& threshold,
                                          std::int64_t point_count) {
  const auto times = detail::positive_product;
  const auto plus = detail::saturating_sum;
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

detail::PlanningLimitsAt ThresholdSpec::planning_limits_at(const detail::ExperimentObject& object) {
  return {detail::pointer_child(object.at("threshold"), "prior"),
          "its thresholds x levels x prior grid points"};
}

}  // namespace bikeofc::spec
