#pragma once
// The threshold kind's jobs: its trials, placed round by round (threshold_rounds.hpp) from the
// trials stored (threshold_coordinator.cpp).

#include <cstdint>
#include <memory>
#include <string>

#include "bikeofc/coordinator/adaptive_rounds.hpp"
#include "bikeofc/coordinator/coordinator_kind.hpp"

namespace bikeofc::coordinator {

template <>
struct CoordinatorKind<spec::ThresholdComputation> {
  static std::unique_ptr<AdaptiveRounds> rounds(std::int64_t experiment_id,
                                                const spec::ExperimentSpec& experiment);
  static std::string accepted(const spec::ExperimentSpec& experiment) {
    return "up to " + std::to_string(experiment.results_total()) + " trials in rounds";
  }
};

}  // namespace bikeofc::coordinator
