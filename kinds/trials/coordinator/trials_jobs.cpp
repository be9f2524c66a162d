// The trials kind's jobs (trials_coordinator.hpp): how many trials a job runs, and the jobs of
// a few points.

#include <algorithm>

#include "bikeofc/protocol/messages.hpp"
#include "trials/coordinator/trials_coordinator.hpp"

namespace bikeofc::coordinator {
namespace {

constexpr double target_job_seconds = 0.3;
constexpr std::int64_t min_jobs_per_experiment = 64;

}  // namespace

using TrialsJobs = CoordinatorKind<spec::TrialsComputation>;

std::int64_t TrialsJobs::job_size(const spec::ExperimentSpec& experiment,
                                  const spec::TrialsComputation& trials) {
  const std::int64_t trials_per_point = std::max<std::int64_t>(trials.trials_per_point, 1);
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
  if (trials.store == spec::TrialStore::summary) {
    const std::int64_t blocks = (size + core::kSummaryBlockTrials - 1) / core::kSummaryBlockTrials;
    size = std::min(trials_per_point, blocks * core::kSummaryBlockTrials);
  }
  return size;
}

std::vector<Job> TrialsJobs::plan_points(std::int64_t experiment_id, std::int64_t begin,
                                         std::int64_t end, const spec::TrialsComputation& trials,
                                         std::int64_t job_size, const JobCursor::Stored& stored) {
  return plan_point_jobs(experiment_id, begin, end, trials.trials_per_point, job_size,
                         stored.trial_keys(begin, end), trials.store == spec::TrialStore::summary);
}

std::string TrialsJobs::accepted(const spec::ExperimentSpec& experiment) {
  return std::to_string(experiment.results_total()) + " trials in jobs of up to " +
         std::to_string(job_size_for(experiment));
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

}  // namespace bikeofc::coordinator
