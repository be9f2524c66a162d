#pragma once
// The trials kind's jobs (trials_jobs.cpp): runs of consecutive trials of one sweep point,
// planned a few points at a time by JobCursor.

#include <cstdint>
#include <string>
#include <vector>

#include "bikeofc/coordinator/coordinator_kind.hpp"
#include "bikeofc/coordinator/job_plan.hpp"

namespace bikeofc::coordinator {

/// As plan_jobs for the trials of the points [point_begin, point_end) only (`stored` holds
/// keys of those points); `summarize`: the jobs return summary blocks (the job size is then
/// a multiple of core::kSummaryBlockTrials, and what is stored whole blocks).
std::vector<Job> plan_point_jobs(std::int64_t experiment_id, std::int64_t point_begin,
                                 std::int64_t point_end, std::int64_t trials_per_point,
                                 std::int64_t job_size, const TrialKeys& stored,
                                 bool summarize = false);

template <>
struct CoordinatorKind<spec::TrialsComputation> {
  /// job_size_for's trials per job.
  static std::int64_t job_size(const spec::ExperimentSpec& experiment,
                               const spec::TrialsComputation& trials);
  static std::vector<Job> plan_points(std::int64_t experiment_id, std::int64_t begin,
                                      std::int64_t end, const spec::TrialsComputation& trials,
                                      std::int64_t job_size, const JobCursor::Stored& stored);
  static std::string accepted(const spec::ExperimentSpec& experiment);
};

}  // namespace bikeofc::coordinator
