// `bikeofc workers [--deployment NAME] [--domain N] [--format table|json]`: the workers the
// coordinator knows, as HTCondor's condor_status lists machines: host, slots, jobs done, the
// trials and analyses the coordinator accepted from it (counted as each result arrives; the
// worker's own count, trials_executed in JSON, comes with its status every few seconds), the jobs
// running now with their progress and time to deadline, and each worker's state (active; blocked:
// some slots hold jobs that missed their deadline; quarantined: it missed deadlines in a row and
// gets no more jobs; refused: of another core version, the reason on the line below).

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment_options.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace bikeofc::cli {
namespace {

void print_workers_table(const nlohmann::json& workers, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "%-28s %-16s %5s %4s %8s %10s %8s %6s  %s\n", "WORKER", "HOST",
                "SLOTS", "BUSY", "JOBS", "TRIALS", "ANALYSES", "MISSED", "STATE");
  out << line;
  for (const auto& worker : workers) {
    std::snprintf(line, sizeof line, "%-28.28s %-16.16s %5d %4zu %8lld %10lld %8lld %6lld  %s\n",
                  worker.value("name", "").c_str(), worker.value("host", "").c_str(),
                  worker.value("slots", 0), worker.at("current").size(),
                  static_cast<long long>(worker.value("jobs_done", std::int64_t{0})),
                  static_cast<long long>(worker.value("trials", std::int64_t{0})),
                  static_cast<long long>(worker.value("analyses", std::int64_t{0})),
                  static_cast<long long>(worker.value("deadlines_missed", std::int64_t{0})),
                  worker.value("state", "").c_str());
    out << line;
    if (worker.contains("reason")) out << "    " << worker.value("reason", "") << "\n";
    for (const auto& job : worker.at("current")) {
      std::snprintf(line, sizeof line,
                    "    experiment %lld point %lld %s: %d done, %.1f s, deadline in %.1f s\n",
                    static_cast<long long>(job.value("experiment", std::int64_t{0})),
                    static_cast<long long>(job.value("point", std::int64_t{0})),
                    job.value("work", "").c_str(), job.value("trials_done", 0),
                    job.value("running_seconds", 0.0), job.value("seconds_to_deadline", 0.0));
      out << line;
    }
  }
}

}  // namespace

void register_workers_command(CLI::App& app) {
  struct Options {
    protocol::DeploymentOptions deployment;
    std::string format = "table";
    double timeout = 20.0;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("workers", "Workers of the coordinator, their slots, jobs and state");
  protocol::add_deployment_options(*command, options->deployment);
  add_format_option(*command, options->format, {"table"}, "an array, one object per worker");
  command->add_option("--timeout", options->timeout, "Seconds to wait for the coordinator")
      ->check(CLI::Range(0.1, 86400.0));
  command->callback([options] {
    protocol::CoordinatorClient client(protocol::resolve_deployment(options->deployment));
    const protocol::Reply reply =
        client.call(protocol::RequestKind::workers, 0, "",
                    std::chrono::milliseconds(static_cast<long long>(options->timeout * 1000)));
    if (reply.status == protocol::ReplyStatus::invalid) throw UsageError(reply.message);
    if (reply.status != protocol::ReplyStatus::ok)
      throw std::runtime_error("coordinator: " + reply.message);
    const auto workers = nlohmann::json::parse(reply.text).at("workers");
    if (is_json_format(options->format)) {
      print_json_rows(workers, options->format, std::cout);
    } else {
      print_workers_table(workers, std::cout);
    }
  });
}

}  // namespace bikeofc::cli
