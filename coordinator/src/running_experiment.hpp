#pragma once
// An experiment the coordinator is running: what its jobs are planned from, how far it got,
// and what status shows of it.

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>

#include "bikeofc/coordinator/adaptive_rounds.hpp"
#include "bikeofc/coordinator/job_plan.hpp"
#include "bikeofc/spec/experiment_spec.hpp"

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

}  // namespace bikeofc::coordinator
