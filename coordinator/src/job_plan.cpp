#include "bikeofc/coordinator/job_plan.hpp"

#include <algorithm>
#include <cmath>

#include "bikeofc/core/check.hpp"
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
  const auto* trials = std::get_if<spec::TrialsComputation>(&experiment.computation);
  if (trials == nullptr) return 1;  // an analysis per job
  const std::int64_t trials_per_point = std::max<std::int64_t>(trials->trials_per_point, 1);
  std::int64_t size = experiment.job_size;
  if (size <= 0) {
    size = static_cast<std::int64_t>(target_job_seconds / estimated_trial_seconds(experiment));
    const std::int64_t spread =
        (experiment.results_total() + min_jobs_per_experiment - 1) / min_jobs_per_experiment;
    size = std::min(size, std::max<std::int64_t>(spread, 1));
  }
  size = std::clamp<std::int64_t>(
      size, 1, std::min<std::int64_t>(trials_per_point, protocol::max_job_trials));
  // Even out: ceil(T / ceil(T / size)) gives the same number of jobs, of nearly equal size.
  const std::int64_t jobs = (trials_per_point + size - 1) / size;
  size = (trials_per_point + jobs - 1) / jobs;
  // A summary job returns whole blocks (core/trial_summary.hpp): its trials start at a block.
  if (trials->store == spec::TrialStore::summary) {
    const std::int64_t blocks = (size + core::kSummaryBlockTrials - 1) / core::kSummaryBlockTrials;
    size = std::min(trials_per_point, blocks * core::kSummaryBlockTrials);
  }
  return size;
}

std::vector<Job> plan_point_jobs(std::int64_t experiment_id, std::int64_t point_begin,
                                 std::int64_t point_end, std::int64_t trials_per_point,
                                 std::int64_t size, const TrialKeys& stored, bool summarize) {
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
                {experiment_id, point,
                 protocol::TrialRange{run_start, static_cast<std::int32_t>(trial - run_start),
                                      summarize}});
          }
          run_start = trial + 1;
        }
      }
      if (end > run_start)
        jobs.push_back({experiment_id, point,
                        protocol::TrialRange{run_start, static_cast<std::int32_t>(end - run_start),
                                             summarize}});
    }
  }
  return jobs;
}

std::vector<Job> plan_point_analyses(std::int64_t experiment_id, std::int64_t point_begin,
                                     std::int64_t point_end, const AnalysedPoints& analysed) {
  std::vector<Job> jobs;
  auto next_analysed = analysed.begin();
  for (std::int64_t point = point_begin; point < point_end; ++point) {
    while (next_analysed != analysed.end() && *next_analysed < point) ++next_analysed;
    if (next_analysed != analysed.end() && *next_analysed == point) continue;
    jobs.push_back({experiment_id, point, protocol::PointAnalysis{}});
  }
  return jobs;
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
  // Its trials are placed round by round, not planned per point (ExperimentIntake refuses it).
  BIKEOFC_CHECK(!std::holds_alternative<spec::ThresholdComputation>(computation_),
                "a threshold experiment has no JobCursor");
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
      if (const auto* trials = std::get_if<spec::TrialsComputation>(&computation_)) {
        buffered_ = plan_point_jobs(experiment_id_, next_point_, end, trials->trials_per_point,
                                    job_size_, stored_.trial_keys(next_point_, end),
                                    trials->store == spec::TrialStore::summary);
      } else {
        buffered_ = plan_point_analyses(experiment_id_, next_point_, end,
                                        stored_.analysed_points(next_point_, end));
      }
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
