#pragma once
// The experiments whose jobs are placed round by round from their stored results (threshold
// and boundary experiments, docs/ADAPTIVE.md), as the coordinator runs them: one interface
// over ThresholdRounds and BoundaryRounds.

#include <memory>
#include <vector>

#include "bikeofc/coordinator/job_plan.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::coordinator {

class AdaptiveRounds {
 public:
  virtual ~AdaptiveRounds() = default;
  /// Brings the rounds up to what `store` holds of the experiment, stores what they derive
  /// from it (thresholds, boundaries) and returns the jobs of the current rounds not stored.
  /// For a caller with none of the experiment's jobs queued, running or waiting to be
  /// stored. @throws what the store throws.
  virtual std::vector<Job> advance(storage::ResultStore& store) = 0;
  /// Nothing more to place.
  virtual bool done() const = 0;
};

/// A threshold or boundary experiment (a kind with rounds, coordinator_kind.hpp): its jobs are
/// placed round by round.
bool is_adaptive(const spec::Computation& computation);
bool is_adaptive(const spec::ExperimentSpec& experiment);

/// The rounds of `experiment`; null for a grid experiment (trials or stability), whose jobs
/// JobCursor plans.
std::unique_ptr<AdaptiveRounds> make_adaptive_rounds(std::int64_t experiment_id,
                                                     const spec::ExperimentSpec& experiment);

}  // namespace bikeofc::coordinator
