// The stability kind's reports (stability_report.hpp): what `results`, `plot`, `check`, the
// dashboard and the Python module read of its analyses.

#include "stability/report/stability_report.hpp"

#include <variant>

#include "bikeofc/core/point_stability.hpp"
#include "result_rows.hpp"
#include "stability/report/stability_plot.hpp"
#include "stability/report/stability_results.hpp"
#include "usage_error.hpp"

namespace bikeofc::cli {

using StabilityReport = ReportKind<spec::StabilityComputation>;

void StabilityReport::print_results(storage::ResultStore& store,
                                    const storage::ExperimentRow& experiment,
                                    const ResultsRequest& request, std::ostream& out) {
  if (request.trials) refuse_trials_flag(request.id, spec::StabilityComputation::kName);
  print_stability_results(experiment, store.point_stabilities(request.id), request.format, out);
}

void StabilityReport::plot(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                           const PlotRequest& request) {
  std::vector<BoundaryOverlay> overlays;
  for (const std::int64_t id : request.boundaries_of) {
    const auto other = store.experiment(id);
    if (!other || !std::holds_alternative<spec::StabilityComputation>(other->computation))
      throw UsageError("--boundary-of " + std::to_string(id) + ": " +
                       (other ? "experiment " + std::to_string(id) + " is not" : "there is no") +
                       " stability experiment" + (other ? "" : " of that id") + " in " +
                       request.db);
    if (other->axes != experiment.axes)
      throw UsageError("--boundary-of " + std::to_string(id) +
                       ": its axes differ from experiment " + std::to_string(request.id) +
                       "'s; a boundary is drawn over the map of the same axes");
    overlays.push_back({other->name, store.point_stabilities(id)});
  }
  plot_stability_map(experiment, store.point_stabilities(request.id), request.out, request.title,
                     request.figure, overlays);
}

DashboardPoints StabilityReport::dashboard_points(storage::ResultStore& store,
                                                  const storage::ExperimentRow& experiment) {
  DashboardPoints answer;
  const auto rows = store.point_stabilities(experiment.id);
  for (const auto& row : rows) answer.points.push_back(point_stability_json(experiment.axes, row));
  answer.caption = stability_caption(experiment, rows, {});
  return answer;
}

std::int64_t StabilityReport::time_sample(const spec::ExperimentSpec&,
                                          const spec::SweepPoint& point) {
  core::point_stability(point.point);
  return 1;
}

KindTable StabilityReport::python_table(storage::ResultStore& store,
                                        const storage::ExperimentRow& experiment) {
  KindTable table;
  for (const auto& row : store.point_stabilities(experiment.id))
    table.rows.push_back(point_stability_json(experiment.axes, row));
  table.shape = point_stability_json(experiment.axes, {});
  return table;
}

}  // namespace bikeofc::cli
