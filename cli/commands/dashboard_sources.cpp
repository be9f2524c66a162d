#include "dashboard_sources.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <variant>

#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/protocol/child_process.hpp"
#include "bikeofc/spec/threshold_edges.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "boundary_results.hpp"
#include "commands.hpp"
#include "conventions.hpp"
#include "experiment_captions.hpp"
#include "failed_jobs_report.hpp"
#include "result_rows.hpp"
#include "stability_plot.hpp"
#include "status_report.hpp"
#include "threshold_figure.hpp"
#include "threshold_plot.hpp"
#include "threshold_results.hpp"

namespace bikeofc::cli {
namespace {

using nlohmann::json;

/// Every failed job of the report, each with its experiment's id.
json failed_jobs_of(const StatusReport& report) {
  json list = json::array();
  for (const auto& [id, jobs] : report.failed_jobs) {
    for (json job : failed_jobs_json(jobs)) {
      job["experiment"] = id;
      list.push_back(std::move(job));
    }
  }
  return list;
}

/// The experiment (its progress keys and axes) and its per-point rows.
std::optional<json> points_in(const std::string& database_path, std::int64_t id) {
  storage::ResultStore store(database_path, storage::OpenMode::read_only);
  const auto experiment = store.experiment(id);
  if (!experiment) return std::nullopt;
  json about = storage::progress_json(*experiment);
  about["axes"] = experiment->axes;
  // ordered_json: the rows as `results` builds them; json for the answer.
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  std::string caption;
  if (std::holds_alternative<spec::StabilityComputation>(experiment->computation)) {
    const auto rows = store.point_stabilities(id);
    for (const auto& row : rows) points.push_back(point_stability_json(experiment->axes, row));
    caption = stability_caption(*experiment, rows, {});
  } else {
    const auto summaries = store.point_summaries(id);
    for (const auto& summary : summaries)
      points.push_back(point_summary_json(experiment->axes, summary));
    caption = trials_caption(*experiment, summaries, {});
  }
  return json{{"experiment", std::move(about)},
              {"points", json::parse(points.dump())},
              {"caption", caption}};
}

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

/// The thresholds as `results` prints them, the trials binned by level (grid_point, level and
/// the per-point row of `results`) and the fitted curves as `plot` draws them (grid_point,
/// edge, samples: [stimulus, P(skid)] pairs), threshold_figure.hpp.
std::optional<json> thresholds_in(const std::string& database_path, std::int64_t id) {
  storage::ResultStore store(database_path, storage::OpenMode::read_only);
  const auto experiment = store.experiment(id);
  if (!experiment) return std::nullopt;
  const auto* computation = std::get_if<spec::ThresholdComputation>(&experiment->computation);
  if (!computation)
    throw std::invalid_argument("experiment " + std::to_string(id) + " is a " +
                                spec::kind_name(experiment->computation) +
                                " experiment: it has no thresholds");
  json about = storage::progress_json(*experiment);
  about["axes"] = experiment->axes;
  about["threshold"] = threshold_axis_json(*computation);
  const std::vector<storage::StoredThreshold> rows = store.thresholds(id);
  nlohmann::ordered_json thresholds = nlohmann::ordered_json::array();
  json curves = json::array();
  for (const auto& row : rows) {
    thresholds.push_back(threshold_row_json(*experiment, row));
    json samples = json::array();
    for (const CurveSample& sample : fitted_curve(*computation, row))
      samples.push_back({sample.stimulus, sample.skid_probability});
    curves.push_back(
        {{"grid_point", row.grid_point}, {"edge", row.edge}, {"samples", std::move(samples)}});
  }
  // Every grid point's levels, also those of grid points without a threshold yet.
  const std::vector<storage::PointSummary> points = store.point_summaries(id);
  const std::int64_t grid_points =
      static_cast<std::int64_t>(points.size()) / std::max<std::int64_t>(computation->levels, 1);
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (std::int64_t grid_point = 0; grid_point < grid_points; ++grid_point) {
    for (const ThresholdLevel& level : threshold_levels(*computation, grid_point, points)) {
      nlohmann::ordered_json line;
      line["grid_point"] = grid_point;
      line["level"] = level.level;  // its stimulus value is the row's value of the stimulus axis
      line.update(point_summary_json(experiment->axes, level.summary));
      levels.push_back(std::move(line));
    }
  }
  return json{{"experiment", std::move(about)},
              {"thresholds", json::parse(thresholds.dump())},
              {"levels", json::parse(levels.dump())},
              {"curves", std::move(curves)},
              {"caption", threshold_caption(*experiment, {})}};
}

/// The boundaries as `results` prints them and the analysed points as `plot` draws them.
std::optional<json> boundaries_in(const std::string& database_path, std::int64_t id) {
  storage::ResultStore store(database_path, storage::OpenMode::read_only);
  const auto experiment = store.experiment(id);
  if (!experiment) return std::nullopt;
  if (!std::holds_alternative<spec::BoundaryComputation>(experiment->computation))
    throw std::invalid_argument("experiment " + std::to_string(id) + " is a " +
                                spec::kind_name(experiment->computation) +
                                " experiment: it has no boundaries");
  json about = storage::progress_json(*experiment);
  about["axes"] = experiment->axes;
  const PlaneAxes plane = boundary_plane(*experiment);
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
  const std::vector<storage::StoredBoundary> rows = store.boundaries(id);
  nlohmann::ordered_json boundaries = nlohmann::ordered_json::array();
  for (const auto& row : rows) boundaries.push_back(boundary_row_json(*experiment, row));
  json samples = json::array();
  const auto drawn = plane_boundaries(*experiment, rows, store.stored_analyses(id));
  for (std::size_t k = 0; k < drawn.size(); ++k)
    for (const auto& sample : drawn[k].samples)
      samples.push_back({{"grid_point", rows[k].grid_point},
                         {"x", sample.x},
                         {"y", sample.y},
                         {"stable", sample.stable}});
  return json{{"experiment", std::move(about)},
              {"boundaries", json::parse(boundaries.dump())},
              {"samples", std::move(samples)},
              {"caption", boundary_caption(*experiment, rows, {})}};
}

/// The experiment's page header: its progress, the spec it was stored with and its
/// conventions line (as results headers and figures name them).
std::optional<json> about_in(const std::string& database_path, std::int64_t id) {
  storage::ResultStore store(database_path, storage::OpenMode::read_only);
  const auto experiment = store.experiment(id);
  if (!experiment) return std::nullopt;
  json about = storage::progress_json(*experiment);
  about["axes"] = experiment->axes;
  about["core_version"] = experiment->core_version;
  about["seed"] = experiment->seed;
  return json{{"experiment", std::move(about)},
              {"spec", json::parse(experiment->spec_json)},
              {"conventions", conventions_line(*experiment)}};
}

/// `bikeofc results ID --db FILE --format csv`, run as this executable's child (the one code
/// path of the command line, as `bikeofc run` prints its results): its output.
std::optional<std::string> results_csv_in(const std::string& database_path, std::int64_t id) {
  {
    storage::ResultStore store(database_path, storage::OpenMode::read_only);
    if (!store.experiment(id)) return std::nullopt;
  }
  std::error_code error;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", error).string();
  if (error) throw std::runtime_error("cannot find this executable to print the results");
  std::string name =
      (std::filesystem::temp_directory_path() / "bikeofc-dashboard-csv-XXXXXX").string();
  const int fd = mkstemp(name.data());
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for the CSV in " + name);
  close(fd);
  struct Removed {
    std::string path;
    ~Removed() { std::filesystem::remove(path); }
  } removed{name};
  protocol::ChildProcess results(
      {self, "results", std::to_string(id), "--db", database_path, "--format", "csv"}, name);
  const auto code = results.wait_for(std::chrono::seconds(60));  // the destructor stops it
  std::ifstream in(name);
  std::ostringstream text;
  text << in.rdbuf();
  if (code != 0)
    throw std::runtime_error("bikeofc results " + std::to_string(id) + " --format csv failed (" +
                             (code ? "status " + std::to_string(*code) : "timed out") +
                             "): " + text.str());
  return text.str();
}

}  // namespace

DatabaseDashboardSource::DatabaseDashboardSource(std::string database_path)
    : database_path_(std::move(database_path)) {
  // Fails now, naming the file, rather than at the first request.
  storage::ResultStore check(database_path_, storage::OpenMode::read_only);
}

json DatabaseDashboardSource::experiments() {
  return status_json(status_from_database(database_path_, 0));
}

json DatabaseDashboardSource::workers() { return nullptr; }

json DatabaseDashboardSource::failures() {
  return json{{"failed_jobs", failed_jobs_of(status_from_database(database_path_, 0))},
              {"stuck_jobs", nullptr}};
}

std::optional<json> DatabaseDashboardSource::points(std::int64_t id) {
  return points_in(database_path_, id);
}

std::optional<json> DatabaseDashboardSource::thresholds(std::int64_t id) {
  return thresholds_in(database_path_, id);
}

std::optional<json> DatabaseDashboardSource::about(std::int64_t id) {
  return about_in(database_path_, id);
}

std::optional<std::string> DatabaseDashboardSource::results_csv(std::int64_t id) {
  return results_csv_in(database_path_, id);
}

std::optional<std::string> DatabaseDashboardSource::read_only_reason() const {
  return "read-only: this dashboard reads the database " + database_path_ +
         "; run it with --deployment (or the coordinator with --http) to cancel";
}

json DatabaseDashboardSource::cancel(std::int64_t) {
  throw std::invalid_argument(*read_only_reason());
}

CoordinatorDashboardSource::CoordinatorDashboardSource(const protocol::Deployment& deployment,
                                                       std::optional<std::string> database_path,
                                                       std::chrono::milliseconds timeout)
    : client_(deployment), database_path_(std::move(database_path)), timeout_(timeout) {}

json CoordinatorDashboardSource::experiments() {
  return status_json(status_from_coordinator(client_, 0, timeout_));
}

json CoordinatorDashboardSource::workers() {
  return coordinator_answer(client_, protocol::RequestKind::workers, 0, timeout_).at("workers");
}

json CoordinatorDashboardSource::failures() {
  const StatusReport report = status_from_coordinator(client_, 0, timeout_);
  return json{{"failed_jobs", failed_jobs_of(report)},
              {"stuck_jobs", report.coordinator.value("stuck_jobs", json::array())}};
}

std::optional<json> CoordinatorDashboardSource::points(std::int64_t id) {
  if (!database_path_)
    throw std::runtime_error("no database: give the dashboard --db FILE for the per-point tables");
  return points_in(*database_path_, id);
}

std::optional<json> DatabaseDashboardSource::boundaries(std::int64_t id) {
  return boundaries_in(database_path_, id);
}

std::optional<json> CoordinatorDashboardSource::thresholds(std::int64_t id) {
  if (!database_path_)
    throw std::runtime_error("no database: give the dashboard --db FILE for the thresholds");
  return thresholds_in(*database_path_, id);
}

std::optional<json> CoordinatorDashboardSource::boundaries(std::int64_t id) {
  if (!database_path_)
    throw std::runtime_error("no database: give the dashboard --db FILE for the boundaries");
  return boundaries_in(*database_path_, id);
}

const std::string& CoordinatorDashboardSource::database(const char* what) const {
  if (!database_path_)
    throw std::runtime_error(std::string("no database: give the dashboard --db FILE for ") + what);
  return *database_path_;
}

std::optional<json> CoordinatorDashboardSource::about(std::int64_t id) {
  return about_in(database("the experiment's spec"), id);
}

std::optional<std::string> CoordinatorDashboardSource::results_csv(std::int64_t id) {
  return results_csv_in(database("the results"), id);
}

std::optional<std::string> CoordinatorDashboardSource::read_only_reason() const {
  return std::nullopt;
}

json CoordinatorDashboardSource::cancel(std::int64_t id) {
  try {
    return coordinator_answer(client_, protocol::RequestKind::cancel, id, timeout_);
  } catch (const UsageError& refused) {  // not running, unknown: the request's fault
    throw std::invalid_argument(refused.what());
  }
}

}  // namespace bikeofc::cli
