// bikeofc-coordinator --db FILE [--domain N]: the coordinator service
// (coordinator_service.hpp). Stops cleanly on SIGTERM/SIGINT; unfinished experiments are
// resumed by the next start on the same database.
// Testing only: BIKEOFC_TESTING_CORE_VERSION=V makes it claim core version V.
// Exit codes: 0 after SIGTERM/SIGINT, 2 bad usage, 1 anything else.

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "bikeofc/coordinator/coordinator_service.hpp"
#include "bikeofc/protocol/service_log.hpp"

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested = true; }

}  // namespace

int main(int argc, char** argv) {
  bikeofc::coordinator::CoordinatorOptions options;
  CLI::App app{"bikeofc-coordinator: expands experiments into jobs for bikeofc workers and stores their results"};
  app.add_option("--db", options.database_path, "SQLite result database (created if absent)")->required();
  app.add_option("--domain", options.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--max-trials", options.limits.max_trials_total, "Largest experiment accepted, in trials")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000'000}));
  app.add_option("--max-points", options.limits.max_points, "Most sweep points of one experiment")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000}));
  app.add_option("--max-attempts", options.scheduling.max_attempts,
                 "Attempts per job (failures and missed deadlines) before it is recorded as failed")
      ->check(CLI::Range(1, 100));
  auto& deadlines = options.scheduling.deadlines;
  app.add_option("--deadline-floor", deadlines.floor_seconds,
                 "Least time a job may go without a result or progress report before it is run elsewhere [s]")
      ->check(CLI::Range(1.0, 86400.0));
  app.add_option("--deadline-cap", deadlines.cap_seconds, "Most time a job's deadline allows [s]")
      ->check(CLI::Range(1.0, 864000.0));
  app.add_option("--deadline-factor", deadlines.safety_factor,
                 "A job's allowance in multiples of its expected run time (from measured trial times)")
      ->check(CLI::Range(1.0, 1000.0));
  app.add_option("--quarantine-after", deadlines.quarantine_after,
                 "Missed deadlines in a row after which a worker gets no more jobs")
      ->check(CLI::Range(1, 1000));
  try {
    app.parse(argc, argv);
    if (options.scheduling.deadlines.cap_seconds < options.scheduling.deadlines.floor_seconds) {
      throw CLI::ValidationError("--deadline-cap", "must be at least --deadline-floor");
    }
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  if (const char* version = std::getenv("BIKEOFC_TESTING_CORE_VERSION")) options.core_version_override = version;
  std::signal(SIGTERM, request_stop);
  std::signal(SIGINT, request_stop);
  try {
    bikeofc::coordinator::run_coordinator(options, stop_requested);
  } catch (const std::exception& error) {
    bikeofc::protocol::log_line("coordinator", std::string("fatal: ") + error.what());
    return 1;
  }
  return 0;
}
