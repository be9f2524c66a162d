#include "bikeofc/coordinator/adaptive_rounds.hpp"

#include "bikeofc/kinds/coordinator_kinds.hpp"

namespace bikeofc::coordinator {
namespace {

/// An adaptive kind: its jobs are placed round by round (coordinator_kind.hpp).
template <class Kind>
concept HasRounds = requires(const spec::ExperimentSpec& experiment) {
  CoordinatorKind<Kind>::rounds(0, experiment);
};

}  // namespace

bool is_adaptive(const spec::Computation& computation) {
  return std::visit([]<class Kind>(const Kind&) { return HasRounds<Kind>; }, computation);
}

bool is_adaptive(const spec::ExperimentSpec& experiment) {
  return is_adaptive(experiment.computation);
}

std::unique_ptr<AdaptiveRounds> make_adaptive_rounds(std::int64_t experiment_id,
                                                     const spec::ExperimentSpec& experiment) {
  return std::visit(
      [&]<class Kind>(const Kind&) -> std::unique_ptr<AdaptiveRounds> {
        if constexpr (HasRounds<Kind>) {
          return CoordinatorKind<Kind>::rounds(experiment_id, experiment);
        } else {
          return nullptr;
        }
      },
      experiment.computation);
}

}  // namespace bikeofc::coordinator
