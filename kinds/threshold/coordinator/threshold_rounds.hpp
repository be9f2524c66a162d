#pragma once
// The rounds of a threshold experiment ("kind": "threshold", docs/ADAPTIVE.md). Each grid
// point (a point of the axes other than the stimulus) has one threshold, or two for a window
// (its falling lower edge on [low, inside], its rising upper edge on [inside, high], each on
// the stimulus levels of its side). A threshold runs in rounds: round 0 is placed on the
// prior (analysis::place_round), round r on the posterior of the stored skid counts of rounds
// 0..r-1, so the trials depend on the spec and the stored results alone, never on arrival
// order, worker count or restarts. A threshold stops when its credible interval is no wider
// than interval_width (converged) or its trial_budget is spent.
//
// Trials are ordinary trials: the round's levels sorted, its trials numbered on from the
// threshold's trials so far (a window's upper edge from trial_budget, so that the two edges
// never share a (point, trial) key), each stored at the sweep point of its (grid point, level)
// with the noise of (experiment seed, point, trial) as in a grid experiment.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bikeofc/analysis/threshold_posterior.hpp"
#include "bikeofc/coordinator/job_plan.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::coordinator {

class ThresholdRounds {
 public:
  /// Plans round 0 of every threshold. `experiment` must be a threshold experiment.
  ThresholdRounds(std::int64_t experiment_id, const spec::ExperimentSpec& experiment);
  ~ThresholdRounds();

  /// Brings every threshold up to the stored trials `stored` (sorted by point and trial, as
  /// ResultStore::trial_outcomes gives them), together with those of incomplete rounds passed
  /// before: `stored` may be every stored trial, or only those stored since the last call
  /// (ResultStore::trial_outcomes_after), so that a round reads only its own trials. While a
  /// threshold's current round is stored completely, its counts enter the posterior and it
  /// stops or gets its next round. Returns the jobs of the current rounds' trials not stored
  /// (after a restart, those of an incomplete round). For a caller with none of the experiment's
  /// jobs queued, running or waiting to be stored, so that a round is published only once.
  std::vector<Job> advance(const std::vector<storage::TrialOutcomeKey>& stored);
  /// Every threshold converged or spent its budget.
  bool done() const;
  /// The thresholds as the store keeps them, from the rounds stored so far.
  std::vector<storage::StoredThreshold> rows() const;

 private:
  struct Threshold;
  std::int64_t experiment_id_;
  std::int64_t levels_;
  spec::ThresholdComputation computation_;
  std::vector<Threshold> thresholds_;
  // (point, trial) -> skid of stored trials of rounds not yet complete.
  std::map<std::pair<std::int64_t, std::int64_t>, bool> unconsumed_;
};

}  // namespace bikeofc::coordinator
