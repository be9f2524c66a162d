// The limits on what one experiment costs (experiment_sections.hpp): the results it stores,
// and for an adaptive experiment what planning its rounds costs the coordinator.

#include "bikeofc/spec/planning_cost.hpp"
#include "experiment_sections.hpp"
#include "saturating.hpp"

namespace bikeofc::spec::detail {
namespace {

void check_results_total(const ExperimentObject& object, const ComputationSection& computation,
                         const std::vector<Axis>& axes, std::int64_t point_count,
                         const SpecLimits& limits) {
  const std::string limit = "more than the limit max_results_per_experiment = " +
                            std::to_string(limits.max_results_per_experiment) + " per experiment";
  if (const auto& threshold = computation.threshold) {
    const std::int64_t total = results_total(*threshold, point_count);
    if (total > limits.max_results_per_experiment) {
      object.errors.add(
          pointer_child(object.at("threshold"), "trial_budget"),
          std::to_string(point_count / threshold->levels * threshold->thresholds_per_grid_point()) +
              " thresholds x " + std::to_string(threshold->trial_budget) +
              " trials = " + std::to_string(total) + " trials: " + limit);
    }
    return;
  }
  const auto& trials = computation.trials;
  if (!computation.is(StabilityComputation{}) && !trials && !computation.boundary) return;
  const std::int64_t total = saturating_product(point_count, trials.value_or(1));
  if (total > limits.max_results_per_experiment) {
    const std::string what =
        trials ? std::to_string(point_count) + " points x " + std::to_string(*trials) +
                     " trials = " + std::to_string(total) + " trials"
               : std::to_string(point_count) + " points = " + std::to_string(total) + " analyses";
    object.errors.add(axes.empty() ? object.at(trials ? "trials" : "kind") : object.at("sweep"),
                      what + ": " + limit);
  }
}

/// What planning its rounds would cost the coordinator (planning_cost.hpp), refused before
/// anything is stored rather than found out by the coordinator running out.
void check_planning_cost(const ExperimentObject& object, const ComputationSection& computation,
                         std::int64_t point_count, const SpecLimits& limits) {
  const auto& threshold = computation.threshold;
  if (!threshold && !computation.boundary) return;
  const Computation adaptive =
      threshold ? Computation(*threshold) : Computation(*computation.boundary);
  const PlanningCost cost = planning_cost(adaptive, point_count);
  const std::string where = threshold ? pointer_child(object.at("threshold"), "prior")
                                      : pointer_child(object.at("boundary"), "levels");
  const std::string what = threshold ? "its thresholds x levels x prior grid points" : "its points";
  if (cost.bytes > limits.max_planning_bytes) {
    object.errors.add(where, "planning " + what + " needs about " +
                                 std::to_string(cost.bytes >> 20) +
                                 " MiB of the coordinator's memory: more than the limit "
                                 "max_planning_bytes = " +
                                 std::to_string(limits.max_planning_bytes) +
                                 " (fewer thresholds, levels or prior points)");
  }
  if (cost.evaluations > limits.max_planning_evaluations) {
    object.errors.add(where, "planning a round of " + what + " takes about " +
                                 std::to_string(cost.evaluations) +
                                 " grid evaluations: more than the limit "
                                 "max_planning_evaluations = " +
                                 std::to_string(limits.max_planning_evaluations) +
                                 " (fewer thresholds, levels, prior points or trials per round)");
  }
}

}  // namespace

void check_result_limits(const ExperimentObject& object, const ComputationSection& computation,
                         const std::vector<Axis>& axes, std::int64_t point_count,
                         const SpecLimits& limits) {
  check_results_total(object, computation, axes, point_count, limits);
  check_planning_cost(object, computation, point_count, limits);
}

}  // namespace bikeofc::spec::detail
