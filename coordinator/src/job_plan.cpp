#include "bikeofc/coordinator/job_plan.hpp"

#include <algorithm>
#include <cmath>

#include "bikeofc/protocol/messages.hpp"

namespace bikeofc::coordinator {
namespace {

constexpr double target_job_seconds = 0.3;
constexpr std::int64_t min_jobs_per_experiment = 64;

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
  const std::int64_t trials_per_point = std::max<std::int64_t>(experiment.trials_per_point, 1);
  std::int64_t size = experiment.job_size;
  if (size <= 0) {
    size = static_cast<std::int64_t>(target_job_seconds / estimated_trial_seconds(experiment));
    const std::int64_t spread =
        (experiment.trials_total() + min_jobs_per_experiment - 1) / min_jobs_per_experiment;
    size = std::min(size, std::max<std::int64_t>(spread, 1));
  }
  size = std::clamp<std::int64_t>(
      size, 1, std::min<std::int64_t>(trials_per_point, protocol::max_job_trials));
  // Even out: ceil(T / ceil(T / size)) gives the same number of jobs, of nearly equal size.
  const std::int64_t jobs = (trials_per_point + size - 1) / size;
  return (trials_per_point + jobs - 1) / jobs;
}

std::vector<Job> plan_point_jobs(std::int64_t experiment_id, std::int64_t point_begin,
                                 std::int64_t point_end, std::int64_t trials_per_point,
                                 std::int64_t size,
                                 const std::vector<std::pair<std::int64_t, std::int64_t>>& stored) {
  std::vector<Job> jobs;
  auto next_stored = stored.begin();
  for (std::int64_t point = point_begin; point < point_end; ++point) {
    // Jobs are aligned to multiples of `size` so a resumed experiment cuts the same jobs.
    for (std::int64_t start = 0; start < trials_per_point; start += size) {
      const std::int64_t end = std::min(start + size, trials_per_point);
      std::int64_t run_start = start;
      for (std::int64_t trial = start; trial < end; ++trial) {
        while (next_stored != stored.end() && *next_stored < std::make_pair(point, trial))
          ++next_stored;
        const bool is_stored =
            next_stored != stored.end() && *next_stored == std::make_pair(point, trial);
        if (is_stored) {
          if (trial > run_start) {
            jobs.push_back(
                {experiment_id, point, run_start, static_cast<std::int32_t>(trial - run_start)});
          }
          run_start = trial + 1;
        }
      }
      if (end > run_start)
        jobs.push_back(
            {experiment_id, point, run_start, static_cast<std::int32_t>(end - run_start)});
    }
  }
  return jobs;
}

std::vector<Job> plan_jobs(const spec::ExperimentSpec& experiment, std::int64_t experiment_id,
                           const std::vector<std::pair<std::int64_t, std::int64_t>>& stored) {
  return plan_point_jobs(experiment_id, 0, experiment.point_count(), experiment.trials_per_point,
                         job_size_for(experiment), stored);
}

JobCursor::JobCursor(std::int64_t experiment_id, std::int64_t point_count,
                     std::int64_t trials_per_point, std::int64_t job_size, StoredKeys stored_keys)
    : experiment_id_(experiment_id),
      point_count_(point_count),
      trials_per_point_(trials_per_point),
      job_size_(std::max<std::int64_t>(job_size, 1)),
      stored_keys_(std::move(stored_keys)) {}

std::vector<Job> JobCursor::next(std::size_t max) {
  std::vector<Job> jobs;
  while (jobs.size() < max) {
    if (buffered_.empty()) {
      if (next_point_ >= point_count_) break;
      // Enough points for about `max` jobs, at least one point.
      const std::int64_t jobs_per_point = (trials_per_point_ + job_size_ - 1) / job_size_;
      const std::int64_t points = std::clamp<std::int64_t>(
          static_cast<std::int64_t>(max) / std::max<std::int64_t>(jobs_per_point, 1), 1, 4096);
      const std::int64_t end = std::min(point_count_, next_point_ + points);
      buffered_ = plan_point_jobs(experiment_id_, next_point_, end, trials_per_point_, job_size_,
                                  stored_keys_(next_point_, end));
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
