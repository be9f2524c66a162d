// The threshold kind's reports (threshold_report.hpp): `results` and `plot` of its
// thresholds, the dashboard's thresholds endpoint and the Python module's table.

#include "threshold/report/threshold_report.hpp"

#include <algorithm>
#include <variant>

#include "bikeofc/spec/threshold_edges.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "result_rows.hpp"
#include "threshold/report/threshold_figure.hpp"
#include "threshold/report/threshold_plot.hpp"
#include "threshold/report/threshold_results.hpp"

namespace bikeofc::cli {
namespace {

using nlohmann::json;

/// What the figure needs of the spec: the stimulus axis, the target and each edge's part of
/// the range (where an estimate pinned at an end of it lies).
json threshold_axis_json(const spec::ThresholdComputation& computation) {
  json edges = json::array();
  for (const spec::ThresholdEdge& edge : spec::threshold_edges(computation)) {
    edges.push_back({{"edge", edge.name},
                     {"low", edge.axis.low},
                     {"high", edge.axis.high},
                     {"direction", analysis::to_string(edge.shape.direction)}});
  }
  return json{
      {"stimulus", computation.stimulus},   {"low", computation.axis.low},
      {"high", computation.axis.high},      {"scale", analysis::to_string(computation.axis.scale)},
      {"levels", computation.levels},       {"link", analysis::to_string(computation.shape.link)},
      {"target", computation.shape.target}, {"credibility", computation.credibility},
      {"edges", std::move(edges)}};
}

}  // namespace

using ThresholdReport = ReportKind<spec::ThresholdComputation>;

void ThresholdReport::print_results(storage::ResultStore& store,
                                    const storage::ExperimentRow& experiment,
                                    const ResultsRequest& request, std::ostream& out) {
  if (request.trials) {
    Trials::print_results(store, experiment, request, out);
    return;
  }
  print_threshold_results(experiment, store.thresholds(request.id), request.format, out);
}

std::string ThresholdReport::progress_text(const nlohmann::json& adaptive) {
  const auto count = [&](const char* name) {
    return std::to_string(adaptive.value(name, std::int64_t{0}));
  };
  std::string text = "round " + count("rounds") + ": " + count("converged") + "/" +
                     count("thresholds") + " converged";
  if (adaptive.value("budget_spent", std::int64_t{0}) > 0)
    text += ", " + count("budget_spent") + " budget spent";
  return text;
}

void ThresholdReport::plot(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                           const PlotRequest& request) {
  plot_thresholds(experiment, store.thresholds(request.id), store.point_summaries(request.id),
                  request.out, request.title, request.figure);
}

/// The trials binned by level are grid_point, level and the per-point row of `results`; the
/// fitted curves grid_point, edge and samples: [stimulus, P(skid)] pairs (threshold_figure.hpp).
nlohmann::json ThresholdReport::dashboard_view(storage::ResultStore& store,
                                               const storage::ExperimentRow& experiment) {
  const auto& computation = std::get<spec::ThresholdComputation>(experiment.computation);
  json about = storage::progress_json(experiment);
  about["axes"] = experiment.axes;
  about["threshold"] = threshold_axis_json(computation);
  const std::vector<storage::StoredThreshold> rows = store.thresholds(experiment.id);
  nlohmann::ordered_json thresholds = nlohmann::ordered_json::array();
  json curves = json::array();
  for (const auto& row : rows) {
    thresholds.push_back(threshold_row_json(experiment, row));
    json samples = json::array();
    for (const CurveSample& sample : fitted_curve(computation, row))
      samples.push_back({sample.stimulus, sample.skid_probability});
    curves.push_back(
        {{"grid_point", row.grid_point}, {"edge", row.edge}, {"samples", std::move(samples)}});
  }
  // Every grid point's levels, also those of grid points without a threshold yet.
  const std::vector<storage::PointSummary> points = store.point_summaries(experiment.id);
  const std::int64_t grid_points =
      static_cast<std::int64_t>(points.size()) / std::max<std::int64_t>(computation.levels, 1);
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (std::int64_t grid_point = 0; grid_point < grid_points; ++grid_point) {
    for (const ThresholdLevel& level : threshold_levels(computation, grid_point, points)) {
      nlohmann::ordered_json line;
      line["grid_point"] = grid_point;
      line["level"] = level.level;  // its stimulus value is the row's value of the stimulus axis
      line.update(point_summary_json(experiment.axes, level.summary));
      levels.push_back(std::move(line));
    }
  }
  return json{{"experiment", std::move(about)},
              {"thresholds", json::parse(thresholds.dump())},
              {"levels", json::parse(levels.dump())},
              {"curves", std::move(curves)},
              {"caption", threshold_caption(experiment, {})}};
}

KindTable ThresholdReport::python_table(storage::ResultStore& store,
                                        const storage::ExperimentRow& experiment) {
  KindTable table;
  for (const auto& row : store.thresholds(experiment.id))
    table.rows.push_back(threshold_row_json(experiment, row));
  storage::StoredThreshold shape;
  shape.edge = spec::ThresholdEdgeName::kSingle;  // a row needs a valid edge to be written
  table.shape = threshold_row_json(experiment, shape);
  return table;
}

}  // namespace bikeofc::cli
