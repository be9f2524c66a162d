// The stability kind's jobs (stability_coordinator.hpp): one analysis per point not analysed.

#include "stability/coordinator/stability_coordinator.hpp"

namespace bikeofc::coordinator {

std::vector<Job> CoordinatorKind<spec::StabilityComputation>::plan_points(
    std::int64_t experiment_id, std::int64_t begin, std::int64_t end,
    const spec::StabilityComputation&, std::int64_t, const JobCursor::Stored& stored) {
  return plan_point_analyses(experiment_id, begin, end, stored.analysed_points(begin, end));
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

}  // namespace bikeofc::coordinator
