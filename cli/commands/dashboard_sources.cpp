#include "dashboard_sources.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <variant>

#include "bikeofc/kinds/report_kinds.hpp"
#include "bikeofc/protocol/child_process.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "commands.hpp"
#include "conventions.hpp"
#include "failed_jobs_report.hpp"
#include "status_report.hpp"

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
  const DashboardPoints answer = std::visit(
      [&]<class Kind>(const Kind&) {
        return ReportKind<Kind>::dashboard_points(store, *experiment);
      },
      experiment->computation);
  return json{{"experiment", std::move(about)},
              {"points", json::parse(answer.points.dump())},
              {"caption", answer.caption}};
}

/// The kind's own view `view` of the experiment (ReportKind's kDashboardView).
std::optional<json> kind_view_in(const std::string& database_path, const std::string& view,
                                 std::int64_t id) {
  storage::ResultStore store(database_path, storage::OpenMode::read_only);
  const auto experiment = store.experiment(id);
  if (!experiment) return std::nullopt;
  return std::visit(
      [&]<class Kind>(const Kind&) -> json {
        if constexpr (ReportKind<Kind>::kDashboardView != nullptr) {
          if (view == ReportKind<Kind>::kDashboardView)
            return ReportKind<Kind>::dashboard_view(store, *experiment);
        }
        throw std::invalid_argument("experiment " + std::to_string(id) + " is a " +
                                    std::string(Kind::kName) + " experiment: it has no " + view);
      },
      experiment->computation);
}

/// Every kind's own view, in the kinds' order.
std::vector<std::string> kind_views_of_the_kinds() {
  std::vector<std::string> views;
  spec::for_each_kind([&]<class Kind>(std::type_identity<Kind>) {
    if constexpr (ReportKind<Kind>::kDashboardView != nullptr)
      views.emplace_back(ReportKind<Kind>::kDashboardView);
  });
  return views;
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

std::vector<std::string> DatabaseDashboardSource::kind_views() const {
  return kind_views_of_the_kinds();
}

std::optional<json> DatabaseDashboardSource::kind_view(const std::string& view, std::int64_t id) {
  return kind_view_in(database_path_, view, id);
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

std::vector<std::string> CoordinatorDashboardSource::kind_views() const {
  return kind_views_of_the_kinds();
}

std::optional<json> CoordinatorDashboardSource::kind_view(const std::string& view,
                                                          std::int64_t id) {
  if (!database_path_)
    throw std::runtime_error("no database: give the dashboard --db FILE for the " + view);
  return kind_view_in(*database_path_, view, id);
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
