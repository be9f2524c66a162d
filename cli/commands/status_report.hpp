#pragma once
// The experiments' progress as `bikeofc status` reports it, from the database or from the
// deployment's coordinator; shared by `status` and the dashboard (dashboard_sources.hpp), so
// that both show the same numbers.

#include <chrono>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

using FailedJobsById = std::map<std::int64_t, std::vector<storage::FailedJob>>;

struct StatusReport {
  nlohmann::json experiments = nlohmann::json::array();  // storage::progress_key objects
  // The coordinator's reply without its experiments: workers, workers_quarantined,
  // blocked_slots, stuck_jobs, refused_messages; empty from the database.
  nlohmann::json coordinator = nlohmann::json::object();
  FailedJobsById failed_jobs;  // why results are missing
};

/// The experiments' progress (all when id is 0) and the failed jobs of those that have any,
/// from the database, opened read-only.
StatusReport status_from_database(const std::string& database_path, std::int64_t id);

/// The status reply of the deployment's coordinator (which knows the current rate and the
/// results not yet stored), its experiments' failed_jobs moved into failed_jobs. @throws UsageError
/// for an unknown experiment, std::runtime_error if no coordinator answers within `timeout`.
StatusReport status_from_coordinator(protocol::CoordinatorClient& client, std::int64_t id,
                                     std::chrono::milliseconds timeout);

/// A coordinator's answer to `kind` as JSON. @throws UsageError when it refuses the request
/// (ReplyStatus::invalid), std::runtime_error when it fails or does not answer.
nlohmann::json coordinator_answer(protocol::CoordinatorClient& client, protocol::RequestKind kind,
                                  std::int64_t id, std::chrono::milliseconds timeout);

/// Seconds until an active experiment is done at its measured rate (the coordinator's, over
/// the last ~10 s of that experiment's results); none when it is not running, has no rate, or
/// is adaptive (it stops when it converges).
std::optional<double> eta_seconds(const nlohmann::json& experiment);

/// How far an experiment got, for the tables of `status` and `experiments`: a sweep's share of
/// its results done ("45.0%"); a threshold experiment's rounds and thresholds converged
/// ("round 5: 1/2 converged"), a boundary experiment's levels done (with the coarse grid)
/// and boundaries traced ("level 3/3: 2/2 traced"), whose results totals are a budget, not what
/// they will store.
std::string progress_text(const nlohmann::json& experiment);

/// The experiments as `status --format json` prints them, one object each: the progress keys
/// plus eta_seconds, workers (null from the database) and failed_jobs (when there are any).
nlohmann::json status_json(const StatusReport& report);

}  // namespace bikeofc::cli
