// The limits on what one experiment costs (experiment_sections.hpp): the results it stores,
// and for an adaptive experiment what planning its rounds costs the coordinator. What a kind
// counts and where it is refused is its SpecKind's (kinds/<kind>/spec/).

#include "bikeofc/spec/planning_cost.hpp"
#include "experiment_sections.hpp"

namespace bikeofc::spec::detail {
namespace {

void check_results_total(const ExperimentObject& object, const ComputationSection& computation,
                         const std::vector<Axis>& axes, std::int64_t point_count,
                         const SpecLimits& limits) {
  std::optional<ResultsCount> count;
  visit_kind_named(computation.kind, [&]<class Kind>(std::type_identity<Kind>) {
    count = SpecKind<Kind>::results_count(object, computation, axes, point_count);
  });
  if (!count || count->total <= limits.max_results_per_experiment) return;
  object.errors.add(count->pointer,
                    count->what + ": more than the limit max_results_per_experiment = " +
                        std::to_string(limits.max_results_per_experiment) + " per experiment");
}

/// What planning its rounds would cost the coordinator (planning_cost.hpp), refused before
/// anything is stored rather than found out by the coordinator running out.
void check_planning_cost(const ExperimentObject& object, const ComputationSection& computation,
                         std::int64_t point_count, const SpecLimits& limits) {
  if (!computation.object) return;
  const PlanningCost cost = planning_cost(*computation.object, point_count);
  std::optional<PlanningLimitsAt> at;
  std::visit(
      [&]<class Kind>(const Kind&) {
        if constexpr (requires { SpecKind<Kind>::planning_limits_at(object); })
          at = SpecKind<Kind>::planning_limits_at(object);
      },
      *computation.object);
  if (!at) return;
  const auto& [where, what] = *at;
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
