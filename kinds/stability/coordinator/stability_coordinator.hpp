#pragma once
// The stability kind's jobs (stability_jobs.cpp): one analysis per point, planned a few points
// at a time by JobCursor.

#include <cstdint>
#include <string>
#include <vector>

#include "bikeofc/coordinator/coordinator_kind.hpp"
#include "bikeofc/coordinator/job_plan.hpp"

namespace bikeofc::coordinator {

/// As plan_jobs for the analyses of the points [point_begin, point_end) only (`analysed`
/// holds points of that range).
std::vector<Job> plan_point_analyses(std::int64_t experiment_id, std::int64_t point_begin,
                                     std::int64_t point_end, const AnalysedPoints& analysed);

template <>
struct CoordinatorKind<spec::StabilityComputation> {
  static std::vector<Job> plan_points(std::int64_t experiment_id, std::int64_t begin,
                                      std::int64_t end, const spec::StabilityComputation&,
                                      std::int64_t job_size, const JobCursor::Stored& stored);
  static std::string accepted(const spec::ExperimentSpec&) { return "one analysis each"; }
};

}  // namespace bikeofc::coordinator
