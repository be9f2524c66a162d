#pragma once
// The experiments the coordinator runs, from their start (submitted, or resumed from the
// store at start or by a request) to their end (done, failed, or cancelled): planning their
// jobs into the JobScheduler (a sweep's a few points at a time, an adaptive experiment's
// rounds on the RoundPlanner's thread), storing their results through the ResultBuffer,
// failing one for good with what the store said, the crash-loop breaker, and their progress.
// Plain C++: no DDS.

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>

#include "bikeofc/coordinator/adaptive_rounds.hpp"
#include "bikeofc/coordinator/coordinator_service.hpp"
#include "bikeofc/coordinator/job_plan.hpp"
#include "bikeofc/coordinator/job_scheduler.hpp"
#include "bikeofc/coordinator/result_buffer.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "round_planner.hpp"

namespace bikeofc::coordinator {

/// One experiment the coordinator is running (or has just failed, for status to show).
struct Experiment {
  std::int64_t id = 0;
  spec::ExperimentSpec spec;
  std::unique_ptr<JobCursor> cursor;  // of a trials or stability experiment
  // Of a threshold or boundary experiment: built by the RoundPlanner at the first planning,
  // and away at the planner's while `planning`.
  std::unique_ptr<AdaptiveRounds> rounds;
  bool planning = false;
  // Resumed, and not yet through it (its first round planned or its first results stored):
  // counted in the store's resume_attempts until then (the crash-loop breaker).
  bool resuming = false;
  // In results of the experiment's kind (trials, or points analysed).
  std::int64_t results_total = 0;
  std::int64_t results_stored = 0;  // rows in the database: progress counts these only
  std::int64_t results_failed = 0;
  double estimated_result_seconds = 1e-3;
  bool started = false;  // status set to running
  /// No more jobs to plan: every job of a sweep planned, or every threshold stopped and every
  /// boundary traced (or, as a job of its rounds failed for good, none of them can be
  /// completed).
  bool planned() const {
    if (cursor) return cursor->done();
    return results_failed > 0 || (!planning && rounds && rounds->done());
  }
  std::optional<std::string> failure;  // failed for good (e.g. the disk is full)
  bool failure_persisted = false;
  std::chrono::steady_clock::time_point since = std::chrono::steady_clock::now();
  std::deque<std::pair<std::chrono::steady_clock::time_point, std::int64_t>>
      progress;  // (time, results_stored)
  // The JSON of the last point shipped: consecutive jobs are mostly of the same point.
  std::int64_t cached_point = -1;
  std::string cached_point_json;
  core::PointSpec cached_point_spec;

  const core::PointSpec& point_spec(std::int64_t point) {
    if (point != cached_point) {
      cached_point_spec = spec.point(point).point;
      cached_point_json = spec::point_to_json(cached_point_spec).dump();
      cached_point = point;
    }
    return cached_point_spec;
  }
  const std::string& point_json(std::int64_t point) {
    point_spec(point);
    return cached_point_json;
  }
  double rate() const {  // results per second over the last ~10 s
    if (progress.size() < 2) return 0.0;
    const double dt =
        std::chrono::duration<double>(progress.back().first - progress.front().first).count();
    return dt > 0 ? static_cast<double>(progress.back().second - progress.front().second) / dt
                  : 0.0;
  }
};

class RunningExperiments {
 public:
  RunningExperiments(const CoordinatorOptions& options, std::string core_version,
                     storage::ResultStore& store, ResultBuffer& buffer, JobScheduler& scheduler);

  /// At start: the experiments left queued or running are resumed from their stored spec
  /// (not one of another core version, nor one the crash-loop breaker stops); one left half
  /// accepted by a crash is discarded.
  void resume_unfinished();
  /// The experiment if it runs here (or has just failed, for status to show), else null.
  Experiment* find(std::int64_t id) {
    auto it = experiments_.find(id);
    return it == experiments_.end() ? nullptr : it->second.get();
  }
  const Experiment* running(std::int64_t id) const {
    auto it = experiments_.find(id);
    return it == experiments_.end() ? nullptr : it->second.get();
  }
  /// Why a stored experiment is not run here, if it was refused without storing that.
  const std::string* why_not_resumable(std::int64_t id) const;
  /// Runs an experiment the intake has just stored.
  void add_accepted(std::int64_t id, spec::ExperimentSpec spec) {
    add_experiment(id, std::move(spec), 0);
  }
  /// The replies' texts of a cancel and a resume request. @throws std::invalid_argument
  /// for a request that does not apply (no such experiment, not running, done),
  /// std::exception if the store fails.
  std::string cancel(std::int64_t id);
  std::string resume(std::int64_t id);

  /// Keeps enough jobs queued for `slots` (the accepted workers') and a margin.
  void refill_queue(std::size_t slots);
  /// Collects the rounds the RoundPlanner has planned and queues their jobs.
  void take_planned();
  /// Its first job went out: the experiment is stored as running.
  void mark_started(Experiment& experiment);
  /// A job that failed for good: recorded in the store, its results counted as failed.
  void give_up(const GivenUp& given_up);
  /// Stores the results waiting in the buffer and counts them to their experiments.
  void flush();
  /// Ends every experiment with nothing left to plan, queued, outstanding or to store.
  void finish();
  /// Retries storing the failed experiments' status (a full disk may refuse it).
  void persist_failures();
  void record_progress();
  void log_progress() const;
  /// A clean stop: the experiments being resumed count as resumed (no crash).
  void stopped_cleanly();

 private:
  bool breaks_crash_loop(const storage::ExperimentRow& row);
  void resumed(Experiment& experiment);
  void start_experiment(const storage::ExperimentRow& row);
  void add_experiment(std::int64_t id, spec::ExperimentSpec spec, std::int64_t results_stored);
  void plan_rounds(Experiment& experiment);
  void fail_experiment(Experiment& experiment, const std::string& why);

  const CoordinatorOptions& options_;
  const std::string core_version_;
  storage::ResultStore& store_;
  ResultBuffer& buffer_;
  JobScheduler& scheduler_;
  RoundPlanner planner_;
  std::map<std::int64_t, std::unique_ptr<Experiment>> experiments_;
  std::map<std::int64_t, std::string> not_resumable_;  // experiment id -> why
};

}  // namespace bikeofc::coordinator
