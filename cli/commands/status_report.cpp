#include "status_report.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <type_traits>

#include "bikeofc/kinds/report_kinds.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "commands.hpp"
#include "failed_jobs_report.hpp"

namespace bikeofc::cli {

StatusReport status_from_database(const std::string& database_path, std::int64_t id) {
  storage::ResultStore store(database_path, storage::OpenMode::read_only);
  StatusReport report;
  for (const storage::ExperimentRow& row : store.reported_experiments()) {
    if (id != 0 && row.id != id) continue;
    report.experiments.push_back(storage::progress_json(row));
    if (row.results_failed > 0) report.failed_jobs[row.id] = store.failed_jobs(row.id);
  }
  return report;
}

nlohmann::json coordinator_answer(protocol::CoordinatorClient& client, protocol::RequestKind kind,
                                  std::int64_t id, std::chrono::milliseconds timeout) {
  const protocol::Reply reply = client.call(kind, id, "", timeout);
  if (reply.status == protocol::ReplyStatus::invalid) throw UsageError(reply.message);
  if (reply.status != protocol::ReplyStatus::ok)
    throw std::runtime_error("coordinator: " + reply.message);
  return nlohmann::json::parse(reply.text);
}

StatusReport status_from_coordinator(protocol::CoordinatorClient& client, std::int64_t id,
                                     std::chrono::milliseconds timeout) {
  StatusReport report;
  report.coordinator = coordinator_answer(client, protocol::RequestKind::status, id, timeout);
  report.experiments = report.coordinator.at("experiments");
  report.coordinator.erase("experiments");
  for (auto& experiment : report.experiments) {
    if (!experiment.contains(storage::progress_key::failed_jobs)) continue;
    report.failed_jobs[experiment.at(storage::progress_key::id).get<std::int64_t>()] =
        storage::failed_jobs_from_json(experiment[storage::progress_key::failed_jobs]);
    experiment.erase(storage::progress_key::failed_jobs);
  }
  return report;
}

std::optional<double> eta_seconds(const nlohmann::json& experiment) {
  namespace key = storage::progress_key;
  const double rate = experiment.value(key::rate, 0.0);
  if (experiment.value(key::status, "") != "running" || rate <= 0) return std::nullopt;
  // An adaptive experiment stops when it converges: its results total is a budget.
  if (experiment.contains(key::adaptive)) return std::nullopt;
  const auto left = experiment.value(key::results_total, std::int64_t{0}) -
                    experiment.value(key::results_done, std::int64_t{0});
  return static_cast<double>(std::max<std::int64_t>(left, 0)) / rate;
}

std::string progress_text(const nlohmann::json& experiment) {
  namespace key = storage::progress_key;
  if (const auto adaptive = experiment.find(key::adaptive); adaptive != experiment.end()) {
    // An adaptive kind's progress in its own terms (ReportKind's progress_text).
    const std::string kind = experiment.value(key::kind, "");
    std::optional<std::string> text;
    spec::for_each_kind([&]<class Kind>(std::type_identity<Kind>) {
      if constexpr (requires { ReportKind<Kind>::progress_text(*adaptive); }) {
        if (kind == Kind::kName) text = ReportKind<Kind>::progress_text(*adaptive);
      }
    });
    if (text) return *text;
  }
  const auto done = experiment.value(key::results_done, std::int64_t{0});
  const auto total = experiment.value(key::results_total, std::int64_t{0});
  char text[32];
  std::snprintf(text, sizeof text, "%.1f%%",
                total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 0.0);
  return text;
}

nlohmann::json status_json(const StatusReport& report) {
  nlohmann::json list = nlohmann::json::array();
  for (auto experiment : report.experiments) {
    const auto eta = eta_seconds(experiment);
    experiment["eta_seconds"] = eta ? nlohmann::json(*eta) : nlohmann::json(nullptr);
    experiment["workers"] = report.coordinator.contains("workers") ? report.coordinator["workers"]
                                                                   : nlohmann::json(nullptr);
    const auto id = experiment.value(storage::progress_key::id, std::int64_t{0});
    if (const auto jobs = report.failed_jobs.find(id); jobs != report.failed_jobs.end())
      experiment[storage::progress_key::failed_jobs] = failed_jobs_json(jobs->second);
    list.push_back(std::move(experiment));
  }
  return list;
}

}  // namespace bikeofc::cli
