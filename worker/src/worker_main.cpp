// bikeofc-worker [--threads N] [--deployment NAME] [--domain N]: the worker service
// (worker_service.hpp) of one deployment (protocol/deployment.hpp says how it is found).
//
// Testing only (never set these in production; the worker logs a warning when they are):
//   BIKEOFC_TESTING_CORE_VERSION=V   announce core version V (tests the version check)
//   BIKEOFC_TESTING_TRIAL_SLEEP_US=N sleep N us after each trial or analysis (kill tests)
//   BIKEOFC_TESTING_FAIL_POINT=P     every trial of sweep point P throws (retry tests)
// Exit codes: 0 after SIGTERM/SIGINT, 2 bad usage, 1 anything else.

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "bikeofc/protocol/deployment_options.hpp"
#include "bikeofc/protocol/finite_options.hpp"
#include "bikeofc/protocol/service_log.hpp"
#include "bikeofc/protocol/version_text.hpp"
#include "bikeofc/worker/worker_service.hpp"

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested = true; }

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

}  // namespace

int main(int argc, char** argv) {
  bikeofc::worker::WorkerOptions options;
  options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  CLI::App app{"bikeofc-worker: runs the trial jobs of a bikeofc coordinator"};
  app.set_version_flag("--version", bikeofc::protocol::version_text("bikeofc-worker"));
  app.add_option("--threads", options.threads, "Jobs (trials) run at once; default: hardware cores")
      ->check(CLI::Range(1, 1024));
  bikeofc::protocol::DeploymentOptions deployment_options;
  bikeofc::protocol::add_deployment_options(app, deployment_options);
  bikeofc::protocol::refuse_non_finite_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  try {
    options.deployment = bikeofc::protocol::resolve_deployment(deployment_options);
  } catch (const std::invalid_argument& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 1;
  }
  try {
    options.core_version_override = environment("BIKEOFC_TESTING_CORE_VERSION");
    if (const std::string sleep = environment("BIKEOFC_TESTING_TRIAL_SLEEP_US"); !sleep.empty()) {
      options.trial_sleep_us = std::stoll(sleep);
    }
    if (const std::string point = environment("BIKEOFC_TESTING_FAIL_POINT"); !point.empty()) {
      options.fail_point = std::stoll(point);
    }
  } catch (const std::exception& error) {
    std::cerr << "error: bad BIKEOFC_TESTING_* value: " << error.what() << "\n";
    return 2;
  }
  if (!options.core_version_override.empty() || options.trial_sleep_us > 0 ||
      options.fail_point >= 0) {
    bikeofc::protocol::log_line("worker",
                                "WARNING: BIKEOFC_TESTING_* settings active (for tests only)");
  }
  if (const std::string warning = bikeofc::protocol::default_network_warning(options.deployment);
      !warning.empty())
    bikeofc::protocol::log_line("worker", warning);
  std::signal(SIGTERM, request_stop);
  std::signal(SIGINT, request_stop);
  try {
    bikeofc::worker::run_worker(options, stop_requested);
  } catch (const std::exception& error) {
    bikeofc::protocol::log_line("worker", std::string("fatal: ") + error.what());
    return 1;
  }
  return 0;
}
