// The boundary kind's reports (boundary_report.hpp): `results` and `plot` of its boundaries,
// the dashboard's boundaries endpoint and the Python module's table.

#include "boundary/report/boundary_report.hpp"

#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "boundary/report/boundary_plot.hpp"
#include "boundary/report/boundary_results.hpp"

namespace bikeofc::cli {

using nlohmann::json;
using BoundaryReport = ReportKind<spec::BoundaryComputation>;

void BoundaryReport::print_results(storage::ResultStore& store,
                                   const storage::ExperimentRow& experiment,
                                   const ResultsRequest& request, std::ostream& out) {
  if (request.trials) refuse_trials_flag(request.id, spec::BoundaryComputation::kName);
  print_boundary_results(experiment, store.boundaries(request.id), request.format, out);
}

std::string BoundaryReport::progress_text(const nlohmann::json& adaptive) {
  const auto count = [&](const char* name) {
    return std::to_string(adaptive.value(name, std::int64_t{0}));
  };
  return "level " + count("levels_done") + "/" + count("levels") + ": " + count("traced") + "/" +
         count("boundaries") + " traced";
}

void BoundaryReport::plot(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                          const PlotRequest& request) {
  const auto rows = store.boundaries(request.id);
  plot_boundaries(boundary_plane(experiment),
                  plane_boundaries(experiment, rows, store.stored_analyses(request.id)),
                  request.out, request.title, boundary_caption(experiment, rows, request.figure),
                  request.figure);
}

nlohmann::json BoundaryReport::dashboard_view(storage::ResultStore& store,
                                              const storage::ExperimentRow& experiment) {
  json about = storage::progress_json(experiment);
  about["axes"] = experiment.axes;
  const PlaneAxes plane = boundary_plane(experiment);
  // Each axis's unit as the parameter registry gives it (as the stability maps' labels do).
  const auto unit = [](const std::string& name) {
    const core::Parameter* parameter = core::find_parameter(name);
    return parameter ? std::string(parameter->unit) : std::string();
  };
  about["boundary"] = {{"x", plane.x},
                       {"y", plane.y},
                       {"x_range", {plane.x_range.low, plane.x_range.high}},
                       {"y_range", {plane.y_range.low, plane.y_range.high}},
                       {"x_unit", unit(plane.x)},
                       {"y_unit", unit(plane.y)}};
  const std::vector<storage::StoredBoundary> rows = store.boundaries(experiment.id);
  nlohmann::ordered_json boundaries = nlohmann::ordered_json::array();
  for (const auto& row : rows) boundaries.push_back(boundary_row_json(experiment, row));
  json samples = json::array();
  const auto drawn = plane_boundaries(experiment, rows, store.stored_analyses(experiment.id));
  for (std::size_t k = 0; k < drawn.size(); ++k)
    for (const auto& sample : drawn[k].samples)
      samples.push_back({{"grid_point", rows[k].grid_point},
                         {"x", sample.x},
                         {"y", sample.y},
                         {"stable", sample.stable}});
  return json{{"experiment", std::move(about)},
              {"boundaries", json::parse(boundaries.dump())},
              {"samples", std::move(samples)},
              {"caption", boundary_caption(experiment, rows, {})}};
}

KindTable BoundaryReport::python_table(storage::ResultStore& store,
                                       const storage::ExperimentRow& experiment) {
  KindTable table;
  for (const auto& row : store.boundaries(experiment.id))
    table.rows.push_back(boundary_row_json(experiment, row));
  table.shape = boundary_row_json(experiment, {});
  return table;
}

}  // namespace bikeofc::cli
