#pragma once
// The boundary kind's jobs: the analyses its trace asks for, level by level
// (boundary_rounds.hpp), from the analyses stored (boundary_coordinator.cpp).

#include <cstdint>
#include <memory>
#include <string>

#include "bikeofc/coordinator/adaptive_rounds.hpp"
#include "bikeofc/coordinator/coordinator_kind.hpp"

namespace bikeofc::coordinator {

template <>
struct CoordinatorKind<spec::BoundaryComputation> {
  static std::unique_ptr<AdaptiveRounds> rounds(std::int64_t experiment_id,
                                                const spec::ExperimentSpec& experiment);
  static std::string accepted(const spec::ExperimentSpec&) {
    return "the analyses a boundary trace asks for, level by level";
  }
};

}  // namespace bikeofc::coordinator
