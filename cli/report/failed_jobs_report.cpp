#include "failed_jobs_report.hpp"

#include <map>
#include <ostream>
#include <set>

namespace bikeofc::cli {

void print_failed_jobs(std::int64_t experiment_id, const std::string& results_noun,
                       const std::vector<storage::FailedJob>& jobs, std::ostream& out) {
  if (jobs.empty()) return;
  struct Group {
    std::int64_t results = 0;
    std::set<std::int64_t> points;
  };
  std::map<std::string, Group> by_error;
  for (const auto& job : jobs) {
    Group& group = by_error[job.error];
    group.results += job.count;
    group.points.insert(job.point);
  }
  out << "experiment " << experiment_id << ": failed jobs (after all their attempts):\n";
  constexpr std::size_t kPointsShown = 8;
  for (const auto& [error, group] : by_error) {
    out << "  " << group.results << " " << results_noun << " at " << group.points.size()
        << (group.points.size() == 1 ? " point" : " points") << " (";
    std::size_t shown = 0;
    for (const std::int64_t point : group.points) {
      if (shown == kPointsShown) {
        out << ", ...";
        break;
      }
      out << (shown++ ? ", " : "point ") << point;
    }
    out << "): " << error << "\n";
  }
}

}  // namespace bikeofc::cli
