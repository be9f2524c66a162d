// The trials kind's reports besides its results and figure (trials_report.hpp): the
// dashboard's per-point rows and `check`'s facts.

#include "trials/report/trials_report.hpp"

#include <vector>

#include "bikeofc/core/batched_trials.hpp"
#include "result_rows.hpp"
#include "trials/report/trials_caption.hpp"

namespace bikeofc::cli {

using TrialsReport = ReportKind<spec::TrialsComputation>;

DashboardPoints TrialsReport::dashboard_points(storage::ResultStore& store,
                                               const storage::ExperimentRow& experiment) {
  DashboardPoints answer;
  const auto summaries = store.point_summaries(experiment.id);
  for (const auto& summary : summaries)
    answer.points.push_back(point_summary_json(experiment.axes, summary));
  answer.caption = trials_caption(experiment, summaries, {});
  return answer;
}

nlohmann::ordered_json TrialsReport::store(const spec::TrialsComputation& computation) {
  return spec::store_name(computation.store);
}

std::int64_t TrialsReport::time_sample(const spec::ExperimentSpec& spec,
                                       const spec::SweepPoint& point) {
  const core::PreparedPoint prepared = core::prepare_point(point.point);
  const int width = core::trial_lane_width();
  std::vector<core::TrialKey> keys;
  for (int t = 0; t < width; ++t)
    keys.push_back(
        {spec.seed, static_cast<std::uint64_t>(point.index), static_cast<std::uint64_t>(t)});
  std::vector<core::TrialResult> results(keys.size());
  core::run_trials(prepared, keys, results);
  return width;
}

}  // namespace bikeofc::cli
