// `bikeofc status [ID] [--deployment NAME] [--domain N | --db FILE] [--format table|json]`:
// progress per experiment, with its ETA at the measured rate and why jobs failed (failed_jobs,
// from the coordinator or the database alike). JSON: one object per experiment, the keys of
// storage::progress_key and eta_seconds, workers (null with --db) and failed_jobs (when there are
// any). By default it asks the deployment's coordinator (protocol/deployment.hpp: how the
// deployment is found), which also knows the current rate and results not yet stored; with --db it
// reads the database, without DDS (status_report.hpp, shared with the dashboard).

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment_options.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "commands.hpp"
#include "failed_jobs_report.hpp"
#include "json_output.hpp"
#include "status_report.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

constexpr std::size_t kNameWidth = 32;

void print_status_table(const nlohmann::json& experiments, std::ostream& out) {
  namespace key = storage::progress_key;
  char line[512];
  std::snprintf(line, sizeof line, "%-5s %-*s %-11s %21s %-8s %-38s %8s %10s %10s\n", "ID",
                static_cast<int>(kNameWidth), "NAME", "STATUS", "DONE/TOTAL", "OF", "PROGRESS",
                "FAILED", "RATE/s", "ETA");
  out << line;
  for (const auto& e : experiments) {
    const auto done = e.value(key::results_done, std::int64_t{0});
    const auto total = e.value(key::results_total, std::int64_t{0});
    const double rate = e.value(key::rate, 0.0);
    const std::string status = e.value(key::status, "");
    const auto eta = eta_seconds(e);
    const std::string eta_text = eta ? format_duration(*eta) : "-";
    const std::string rate_text =
        status == "running" && rate > 0 ? std::to_string(static_cast<long long>(rate)) : "-";
    // An adaptive experiment's total is a budget: its progress says how far it got.
    const std::string progress = e.contains(key::adaptive)
                                     ? std::to_string(done)
                                     : std::to_string(done) + "/" + std::to_string(total);
    // Full names, wrapped: two experiments that differ only past the column must not look
    // the same (maris2023-fig9-sdp-speed-*).
    const std::vector<std::string> name = wrap_text(e.value(key::name, ""), kNameWidth);
    std::snprintf(line, sizeof line, "%-5lld %-*s %-11s %21s %-8s %-38s %8lld %10s %10s\n",
                  static_cast<long long>(e.value(key::id, std::int64_t{0})),
                  static_cast<int>(kNameWidth), name.front().c_str(), status.c_str(),
                  progress.c_str(), e.value(key::results, "").c_str(), progress_text(e).c_str(),
                  static_cast<long long>(e.value(key::results_failed, std::int64_t{0})),
                  rate_text.c_str(), eta_text.c_str());
    out << line;
    for (std::size_t i = 1; i < name.size(); ++i) out << "      " << name[i] << "\n";
  }
}

/// Below the table: why experiments failed, and what holds the sweep up (jobs near or past
/// their deadline, slots held by hung threads, quarantined workers, refused messages).
void print_notes(const nlohmann::json& experiments, const FailedJobsById& failed_jobs,
                 const nlohmann::json& coordinator, std::ostream& out) {
  for (const auto& e : experiments) {
    const std::string message = e.value(storage::progress_key::message, "");
    if (!message.empty()) {
      out << "experiment " << e.value(storage::progress_key::id, std::int64_t{0}) << ": " << message
          << "\n";
    }
  }
  for (const auto& e : experiments) {
    const auto id = e.value(storage::progress_key::id, std::int64_t{0});
    if (const auto jobs = failed_jobs.find(id); jobs != failed_jobs.end())
      print_failed_jobs(id, e.value(storage::progress_key::results, ""), jobs->second, out);
  }
  if (coordinator.empty()) return;
  const auto quarantined = coordinator.value("workers_quarantined", std::int64_t{0});
  const auto blocked = coordinator.value("blocked_slots", std::int64_t{0});
  out << coordinator.value("workers", std::int64_t{0}) << " workers";
  if (quarantined > 0)
    out << ", " << quarantined << " quarantined (missed deadlines; see `bikeofc workers`)";
  if (blocked > 0) out << ", " << blocked << " slots held by jobs past their deadline";
  out << "\n";
  for (const auto& worker : coordinator.value("workers_refused", nlohmann::json::array())) {
    out << "refused worker " << worker.value("name", "") << ": " << worker.value("reason", "")
        << "\n";
  }
  const auto database = coordinator.value("database", nlohmann::json::object());
  if (database.value("waiting", false)) {
    out << "waiting for the database for "
        << static_cast<long long>(database.value("waiting_seconds", 0.0))
        << " s (locked by another process)\n";
  }
  for (const auto& job : coordinator.value("stuck_jobs", nlohmann::json::array())) {
    out << "stuck: experiment " << job.value("experiment", std::int64_t{0}) << " point "
        << job.value("point", std::int64_t{0}) << " " << job.value("work", "") << " on "
        << job.value("worker", "") << ", " << job.value("trials_done", 0) << " done after "
        << static_cast<long long>(job.value("running_seconds", 0.0)) << " s, deadline in "
        << static_cast<long long>(job.value("seconds_to_deadline", 0.0)) << " s\n";
  }
  std::int64_t refused = 0;
  for (const auto& [reason, count] :
       coordinator.value("refused_messages", nlohmann::json::object()).items()) {
    refused += count.get<std::int64_t>();
  }
  if (refused > 0)
    out << refused
        << " results refused (not from their assigned worker, a wrong nonce, or implausible "
           "values; see the coordinator's log)\n";
}

}  // namespace

void register_status_command(CLI::App& app) {
  struct Options {
    std::int64_t id = 0;
    protocol::DeploymentOptions deployment;
    std::string database_path;
    std::string format = "table";
    double timeout = 20.0;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("status", "Progress of experiments (all, or one)");
  command->add_option("ID", options->id, "Experiment id (default: all)")
      ->check(CLI::PositiveNumber);
  const auto deployment = protocol::add_deployment_options(*command, options->deployment);
  command
      ->add_option("--db", options->database_path,
                   "Read this database instead of asking the coordinator")
      ->excludes(deployment.deployment)
      ->excludes(deployment.domain);
  add_format_option(*command, options->format, {"table"}, "an array, one object per experiment");
  command->add_option("--timeout", options->timeout, "Seconds to wait for the coordinator")
      ->check(CLI::Range(0.1, 86400.0));
  command->callback([options] {
    StatusReport report;
    if (!options->database_path.empty()) {
      report = status_from_database(options->database_path, options->id);
      if (options->id != 0 && report.experiments.empty())
        throw UsageError("no experiment " + std::to_string(options->id));
    } else {
      protocol::CoordinatorClient client(protocol::resolve_deployment(options->deployment));
      report = status_from_coordinator(
          client, options->id,
          std::chrono::milliseconds(static_cast<long long>(options->timeout * 1000)));
    }
    if (is_json_format(options->format)) {
      print_json_rows(status_json(report), options->format, std::cout);
    } else {
      print_status_table(report.experiments, std::cout);
      print_notes(report.experiments, report.failed_jobs, report.coordinator, std::cout);
    }
  });
}

}  // namespace bikeofc::cli
