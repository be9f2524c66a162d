// The closed-loop trial of [M] Fig 4 (MODEL.md section 4): the batched kernel at width 1
// (batched_trial_kernel.hpp).

#include "bikeofc/core/trial.hpp"

#include <span>

#include "bikeofc/core/check.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "lanes/batched_trial_kernel.hpp"

namespace bikeofc::core {

TrialKey noise_key(const TrialKey& key, RandomNumbers random_numbers) {
  switch (random_numbers) {
    case RandomNumbers::independent:
      return key;
    case RandomNumbers::common:
      // No sweep point has this index (point indices are signed 64-bit in the store), so a
      // common stream never coincides with an independent experiment's.
      return TrialKey{key.seed, ~std::uint64_t{0}, key.trial};
  }
  BIKEOFC_CHECK(false, "an unknown RandomNumbers value");
  return key;
}

const LqgDesign& PreparedPoint::design() const {
  BIKEOFC_CHECK(std::holds_alternative<LqgDesign>(law),
                "the LQG design of a point whose controller is not ofc");
  return std::get<LqgDesign>(law);
}

PreparedPoint prepare_point(const PointSpec& spec) {
  throw_if_invalid(spec);
  if (spec.controller.kind() == ControllerKind::pd_delay) {
    return PreparedPoint{spec,
                         pd_feedback_terms(spec.controller.pd_rider().delayed_rider(),
                                           spec.controller.speed_fraction * spec.model.speed)};
  }
  return PreparedPoint{spec, design_lqg(spec)};
}

// The trial is the batched kernel's at width 1 (the lane type double): one loop for one trial
// and for a batch.
TrialResult run_trial(const PreparedPoint& point, const TrialKey& key) {
  TrialResult result;
  lane_kernel::run_in_lanes<double>(point, std::span(&key, 1), std::span(&result, 1));
  return result;
}

TrialResult run_trial_traced(const PreparedPoint& point, const TrialKey& key,
                             std::vector<TraceSample>& trace) {
  trace.clear();
  trace.reserve(
      static_cast<std::size_t>(point.spec.trial.duration / point.spec.trial.control_interval()) +
      2);
  TrialResult result;
  lane_kernel::run_in_lanes<double>(point, std::span(&key, 1), std::span(&result, 1),
                                    lane_kernel::VectorTrace{trace});
  return result;
}

}  // namespace bikeofc::core
