#include "bikeofc/spec/planning_cost.hpp"

#include "experiment_sections.hpp"

namespace bikeofc::spec {

PlanningCost planning_cost(const Computation& computation, std::int64_t point_count) {
  return std::visit(
      [&]<class Kind>(const Kind& kind) {
        // A kind without rounds (trials, stability) is planned a few points at a time.
        if constexpr (requires { detail::SpecKind<Kind>::planning_cost(kind, point_count); }) {
          return detail::SpecKind<Kind>::planning_cost(kind, point_count);
        } else {
          return PlanningCost{};
        }
      },
      computation);
}

}  // namespace bikeofc::spec
