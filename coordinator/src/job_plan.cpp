#include "bikeofc/coordinator/job_plan.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "bikeofc/core/check.hpp"
#include "bikeofc/kinds/coordinator_kinds.hpp"
#include "bikeofc/protocol/messages.hpp"

namespace bikeofc::coordinator {
namespace {

/// A grid kind: JobCursor plans its jobs a few points at a time (coordinator_kind.hpp).
template <class Kind>
concept HasJobSource = requires(const Kind& kind, const JobCursor::Stored& stored) {
  CoordinatorKind<Kind>::plan_points(0, 0, 0, kind, 1, stored);
};

}  // namespace

double estimated_trial_seconds(const spec::ExperimentSpec& experiment) {
  if (experiment.point_count() == 0) return 1e-3;
  const core::PointSpec point = experiment.point(0).point;
  const double intervals = point.trial.duration / std::max(point.trial.control_interval(), 1e-9);
  // Measured: about 1 us per control interval for the SDP with Dormand-Prince, 3 us for the BDP.
  const double per_interval = point.model.kind == core::ModelKind::bdp ? 3e-6 : 1e-6;
  return std::max(intervals * per_interval, 1e-6);
}

std::int64_t job_size_for(const spec::ExperimentSpec& experiment) {
  return std::visit(
      [&]<class Kind>(const Kind& kind) -> std::int64_t {
        if constexpr (requires { CoordinatorKind<Kind>::job_size(experiment, kind); }) {
          return CoordinatorKind<Kind>::job_size(experiment, kind);
        } else {
          return 1;  // a result per job: an analysis, or a trial its rounds place
        }
      },
      experiment.computation);
}

std::vector<Job> plan_jobs(const spec::ExperimentSpec& experiment, std::int64_t experiment_id,
                           const TrialKeys& stored_trials, const AnalysedPoints& analysed) {
  JobCursor cursor(experiment_id, experiment,
                   {[&](std::int64_t, std::int64_t) { return stored_trials; },
                    [&](std::int64_t, std::int64_t) { return analysed; }});
  std::vector<Job> jobs;
  while (!cursor.done()) {
    auto more = cursor.next(4096);
    jobs.insert(jobs.end(), more.begin(), more.end());
  }
  return jobs;
}

JobCursor::JobCursor(std::int64_t experiment_id, const spec::ExperimentSpec& experiment,
                     Stored stored)
    : experiment_id_(experiment_id),
      point_count_(experiment.point_count()),
      computation_(experiment.computation),
      job_size_(job_size_for(experiment)),
      stored_(std::move(stored)) {
  // An adaptive kind's jobs are placed round by round, not planned per point.
  std::visit(
      []<class Kind>(const Kind&) {
        BIKEOFC_CHECK(HasJobSource<Kind>,
                      "a " + std::string(Kind::kName) + " experiment has no JobCursor");
      },
      computation_);
}

std::vector<Job> JobCursor::next(std::size_t max) {
  std::vector<Job> jobs;
  while (jobs.size() < max) {
    if (buffered_.empty()) {
      if (next_point_ >= point_count_) break;
      // Enough points for about `max` jobs, at least one point.
      const std::int64_t results_per_point = spec::trials_per_point(computation_).value_or(1);
      const std::int64_t jobs_per_point = (results_per_point + job_size_ - 1) / job_size_;
      const std::int64_t points = std::clamp<std::int64_t>(
          static_cast<std::int64_t>(max) / std::max<std::int64_t>(jobs_per_point, 1), 1, 4096);
      const std::int64_t end = std::min(point_count_, next_point_ + points);
      buffered_ = std::visit(
          [&]<class Kind>(const Kind& kind) -> std::vector<Job> {
            if constexpr (HasJobSource<Kind>) {
              return CoordinatorKind<Kind>::plan_points(experiment_id_, next_point_, end, kind,
                                                        job_size_, stored_);
            } else {
              return {};  // never: the constructor refuses an adaptive kind
            }
          },
          computation_);
      std::reverse(buffered_.begin(), buffered_.end());
      next_point_ = end;
      continue;
    }
    jobs.push_back(buffered_.back());
    buffered_.pop_back();
  }
  return jobs;
}

}  // namespace bikeofc::coordinator
