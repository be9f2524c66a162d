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
  app.add_option("--max-trials", options.max_trials_total, "Largest experiment accepted, in trials")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-attempts", options.max_attempts, "Attempts per job before it is recorded as failed")
      ->check(CLI::Range(1, 100));
  try {
    app.parse(argc, argv);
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
