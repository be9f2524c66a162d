#pragma once
// Where `bikeofc dashboard` (and `bikeofc-coordinator --http`, which runs it) gets what it
// shows: the numbers of `bikeofc status --format json` (status_report.hpp) and of `bikeofc
// results --format json` (result_rows.hpp, and each kind's own view from its reports,
// kinds/<kind>/report/), from a result database alone (read-only) or from the deployment's
// coordinator, with its database for the per-point tables.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bikeofc/dashboard/dashboard_source.hpp"
#include "bikeofc/protocol/coordinator_client.hpp"

namespace bikeofc::cli {

/// The database alone: no rate, ETA or workers (as `status --db`), and no cancel.
class DatabaseDashboardSource : public dashboard::DashboardSource {
 public:
  explicit DatabaseDashboardSource(std::string database_path);
  nlohmann::json experiments() override;
  nlohmann::json workers() override;
  nlohmann::json failures() override;
  std::optional<nlohmann::json> points(std::int64_t experiment_id) override;
  std::vector<std::string> kind_views() const override;
  std::optional<nlohmann::json> kind_view(const std::string& view,
                                          std::int64_t experiment_id) override;
  std::optional<nlohmann::json> about(std::int64_t experiment_id) override;
  std::optional<std::string> results_csv(std::int64_t experiment_id) override;
  std::optional<std::string> read_only_reason() const override;
  nlohmann::json cancel(std::int64_t experiment_id) override;

 private:
  std::string database_path_;
};

/// The deployment's coordinator (progress with its live rate, workers, failed and stuck jobs,
/// cancel), and when given its database (the per-point tables).
class CoordinatorDashboardSource : public dashboard::DashboardSource {
 public:
  /// @throws protocol::DdsError if the domain cannot be joined.
  CoordinatorDashboardSource(const protocol::Deployment& deployment,
                             std::optional<std::string> database_path,
                             std::chrono::milliseconds timeout);
  nlohmann::json experiments() override;
  nlohmann::json workers() override;
  nlohmann::json failures() override;
  std::optional<nlohmann::json> points(std::int64_t experiment_id) override;
  std::vector<std::string> kind_views() const override;
  std::optional<nlohmann::json> kind_view(const std::string& view,
                                          std::int64_t experiment_id) override;
  std::optional<nlohmann::json> about(std::int64_t experiment_id) override;
  std::optional<std::string> results_csv(std::int64_t experiment_id) override;
  std::optional<std::string> read_only_reason() const override;
  nlohmann::json cancel(std::int64_t experiment_id) override;

 private:
  protocol::CoordinatorClient client_;
  std::optional<std::string> database_path_;
  std::chrono::milliseconds timeout_;
  /// The database, or a runtime_error saying it is needed `for` what and how to give it.
  const std::string& database(const char* what) const;
};

}  // namespace bikeofc::cli
