#pragma once
// How an experiment is cut into jobs: a job is a run of consecutive trials of one sweep
// point, or one point's stability analysis, executed by one worker and returned as one
// message. A trial job is big enough that messaging costs stay small (target: about 0.3 s of
// work), small enough that the work spreads over the workers and a lost worker costs little.

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "bikeofc/protocol/messages.hpp"
#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::coordinator {

struct Job {
  std::int64_t experiment_id = 0;
  std::int64_t point = 0;
  protocol::JobWork work;  // trials of the point, or its analysis
};

/// (point, trial) keys of stored trials, sorted (as ResultStore::stored_trial_keys gives them).
using TrialKeys = std::vector<std::pair<std::int64_t, std::int64_t>>;
/// Points whose analysis is stored, sorted (as ResultStore::analysed_points gives them).
using AnalysedPoints = std::vector<std::int64_t>;

/// Trials per job of a trials experiment: the spec's job_size when set; otherwise about 0.3 s
/// of estimated work (see estimated_trial_seconds), at most 1/64 of the experiment's trials
/// (so that even a small sweep spreads over many workers), then evened out so that a point's
/// jobs have nearly equal sizes. Depends only on the spec, so a restarted coordinator cuts the
/// same jobs. Always in [1, min(trials_per_point, protocol::max_job_trials)]; a multiple of
/// core::kSummaryBlockTrials (or trials_per_point) for "store": "summary". 1 for a
/// stability experiment: each job is one point's analysis.
std::int64_t job_size_for(const spec::ExperimentSpec& experiment);

/// Rough cost of one trial on one core [s]: control intervals x a per-interval cost of the
/// model (measured on the development machine; only used for job sizing).
double estimated_trial_seconds(const spec::ExperimentSpec& experiment);

/// The jobs covering every result of `experiment` that is not stored, in point order: of a
/// trials experiment every trial not in `stored_trials` (jobs never cross a point and never
/// exceed job_size_for(experiment) trials), of a stability experiment one job per point not
/// in `analysed`.
std::vector<Job> plan_jobs(const spec::ExperimentSpec& experiment, std::int64_t experiment_id,
                           const TrialKeys& stored_trials = {},
                           const AnalysedPoints& analysed = {});

/// Plans an experiment's jobs a few points at a time (each kind's job source:
/// CoordinatorKind<K>::plan_points, coordinator_kind.hpp), so that a sweep of a million points
/// never has all its jobs in memory, and a resumed one never loads every stored key: the
/// same jobs as plan_jobs, in the same order.
class JobCursor {
 public:
  /// What is stored of the points [begin, end): only the one of the experiment's kind is
  /// asked.
  struct Stored {
    std::function<TrialKeys(std::int64_t, std::int64_t)> trial_keys;
    std::function<AnalysedPoints(std::int64_t, std::int64_t)> analysed_points;
  };
  JobCursor(std::int64_t experiment_id, const spec::ExperimentSpec& experiment, Stored stored);
  /// Up to `max` next jobs; fewer only when the experiment has no more.
  std::vector<Job> next(std::size_t max);
  bool done() const { return next_point_ >= point_count_ && buffered_.empty(); }

 private:
  std::int64_t experiment_id_;
  std::int64_t point_count_;
  spec::Computation computation_;
  std::int64_t job_size_;
  Stored stored_;
  std::int64_t next_point_ = 0;
  std::vector<Job> buffered_;  // planned, not yet handed out (in reverse order)
};

}  // namespace bikeofc::coordinator
