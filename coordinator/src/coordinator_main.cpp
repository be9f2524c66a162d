// bikeofc-coordinator --db FILE [--deployment NAME] [--domain N] [--http PORT [--http-bind ADDR]]:
// the coordinator service
// (coordinator_service.hpp) of one deployment (protocol/deployment.hpp says how it is
// found). Before serving it makes sure it is the deployment's only coordinator
// (protocol/coordinator_presence.hpp): with another one live it exits 1, naming it.
// Stops cleanly on SIGTERM/SIGINT; unfinished experiments are resumed by the next start
// on the same database. With --http it also serves the dashboard (docs/DASHBOARD.md) on
// PORT of ADDR (loopback by default): `bikeofc dashboard` of this deployment and database,
// run as a child that dies with it and asks this coordinator over DDS like any client.
// Testing only: BIKEOFC_TESTING_CORE_VERSION=V makes it claim core version V;
// BIKEOFC_TESTING_ALLOW_SECOND_COORDINATOR=1 makes it start beside another coordinator;
// BIKEOFC_TESTING_FAIL_JOB_WRITERS=N makes its first N job writer creations fail;
// BIKEOFC_TESTING_CRASH_PLANNING=1 makes it SIGKILL itself when it starts planning a round;
// BIKEOFC_TESTING_INTAKE_PAUSE_MS=N makes it wait N ms after each transaction of a large
// experiment's points.
// Exit codes: 0 after SIGTERM/SIGINT, 2 bad usage, 1 anything else.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include "bikeofc/coordinator/coordinator_service.hpp"
#include "bikeofc/protocol/child_process.hpp"
#include "bikeofc/protocol/coordinator_presence.hpp"
#include "bikeofc/protocol/deployment_options.hpp"
#include "bikeofc/protocol/finite_options.hpp"
#include "bikeofc/protocol/service_log.hpp"
#include "bikeofc/protocol/version_text.hpp"

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested = true; }

}  // namespace

int main(int argc, char** argv) {
  bikeofc::coordinator::CoordinatorOptions options;
  CLI::App app{
      "bikeofc-coordinator: expands experiments into jobs for bikeofc workers and stores their "
      "results"};
  app.set_version_flag("--version", bikeofc::protocol::version_text("bikeofc-coordinator"));
  app.add_option("--db", options.database_path, "SQLite result database (created if absent)")
      ->required();
  bikeofc::protocol::DeploymentOptions deployment_options;
  bikeofc::protocol::add_deployment_options(app, deployment_options);
  double presence_listen =
      std::chrono::duration<double>(bikeofc::protocol::presence_listen).count();
  // 0 only for a deployment nobody else can have: `bikeofc run`'s fresh private one.
  app.add_option(
         "--presence-listen", presence_listen,
         "Seconds to listen for another coordinator of the deployment, twice, before serving")
      ->check(CLI::Range(0.0, 60.0))
      ->group("");
  app.add_option("--max-trials", options.limits.max_results_per_experiment,
                 "Largest experiment accepted, in results (trials, or points of a stability "
                 "experiment)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000'000}));
  app.add_option("--max-points", options.limits.max_points, "Most sweep points of one experiment")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000}));
  auto* per_submission =
      app.add_option("--max-trials-per-submission", options.limits.max_results_per_submission,
                     "Most results (trials, or points analysed) of one submitted file, over its "
                     "experiments (default: the larger of 10,000,000 and --max-trials)")
          ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000'000}));
  app.add_option("--max-spec-bytes", options.limits.max_spec_bytes,
                 "Largest spec text accepted [bytes]")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 30));
  app.add_option("--max-experiments", options.limits.max_experiments,
                 "Most experiments in one submitted file")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000}));
  app.add_option("--max-planning-bytes", options.limits.max_planning_bytes,
                 "Most memory planning one threshold or boundary experiment's rounds may need, "
                 "as estimated from its spec [bytes]")
      ->check(CLI::Range(std::int64_t{1} << 20, std::int64_t{1} << 40));
  app.add_option("--max-planning-evaluations", options.limits.max_planning_evaluations,
                 "Most grid evaluations planning one round of an adaptive experiment may take")
      ->check(CLI::Range(std::int64_t{1'000'000}, std::int64_t{1'000'000'000'000'000}));
  app.add_option("--max-resume-crashes", options.max_resume_crashes,
                 "Starts in a row whose resumption of an experiment ended the coordinator, "
                 "after which that experiment is marked failed instead of resumed")
      ->check(CLI::Range(1, 1000));
  app.add_option("--max-attempts", options.scheduling.max_attempts,
                 "Attempts per job (failures and missed deadlines) before it is recorded as failed")
      ->check(CLI::Range(1, 100));
  auto& deadlines = options.scheduling.deadlines;
  app.add_option("--deadline-floor", deadlines.floor_seconds,
                 "Least time a job may go without a result or progress report before it is run "
                 "elsewhere [s]")
      ->check(CLI::Range(1.0, 86400.0));
  app.add_option("--deadline-cap", deadlines.cap_seconds, "Most time a job's deadline allows [s]")
      ->check(CLI::Range(1.0, 864000.0));
  app.add_option(
         "--deadline-factor", deadlines.safety_factor,
         "A job's allowance in multiples of its expected run time (from measured trial times)")
      ->check(CLI::Range(1.0, 1000.0));
  app.add_option("--quarantine-after", deadlines.quarantine_after,
                 "Missed deadlines in a row after which a worker gets no more jobs")
      ->check(CLI::Range(1, 1000));
  app.add_option("--max-workers-per-participant", options.workers.max_ids_per_participant,
                 "Most worker ids one DDS participant may announce (a bikeofc-worker has one); "
                 "more are refused")
      ->check(CLI::Range(1, 1024));
  app.add_option("--max-slots-per-worker", options.workers.max_slots_per_worker,
                 "Most slots of one worker given jobs (a worker announcing more gets this many)")
      ->check(CLI::Range(1, 4096));
  int http_port = -1;  // none
  std::string http_bind = "127.0.0.1";
  app.add_option("--http", http_port,
                 "Serve the dashboard on this TCP port (0: a free one; the log names the URL)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--http-bind", http_bind,
                 "Address the dashboard listens on (it has no authentication: keep it local)")
      ->capture_default_str();
  bikeofc::protocol::refuse_non_finite_numbers(app);
  try {
    app.parse(argc, argv);
    if (per_submission->count() == 0) {
      // A file may hold at least one experiment as large as --max-trials allows.
      options.limits.max_results_per_submission = std::max(
          options.limits.max_results_per_submission, options.limits.max_results_per_experiment);
    }
    if (options.scheduling.deadlines.cap_seconds < options.scheduling.deadlines.floor_seconds) {
      throw CLI::ValidationError("--deadline-cap", "must be at least --deadline-floor");
    }
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  if (const char* version = std::getenv("BIKEOFC_TESTING_CORE_VERSION"))
    options.core_version_override = version;
  if (const char* failures = std::getenv("BIKEOFC_TESTING_FAIL_JOB_WRITERS"))
    options.testing_job_writer_failures = std::atoi(failures);
  if (const char* crash = std::getenv("BIKEOFC_TESTING_CRASH_PLANNING"))
    options.testing_crash_planning = std::string(crash) == "1";
  if (const char* pause = std::getenv("BIKEOFC_TESTING_INTAKE_PAUSE_MS"))
    options.testing_intake_pause = std::chrono::milliseconds(std::atoi(pause));
  const char* allow_second = std::getenv("BIKEOFC_TESTING_ALLOW_SECOND_COORDINATOR");
  const bool refuse_second = !(allow_second && std::string(allow_second) == "1");
  try {
    options.deployment = bikeofc::protocol::resolve_deployment(deployment_options);
  } catch (const std::invalid_argument& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 1;
  }
  if (const std::string warning = bikeofc::protocol::default_network_warning(options.deployment);
      !warning.empty())
    bikeofc::protocol::log_line("coordinator", warning);
  std::signal(SIGTERM, request_stop);
  std::signal(SIGINT, request_stop);
  try {
    if (!refuse_second)
      bikeofc::protocol::log_line(
          "coordinator", "WARNING: BIKEOFC_TESTING_ALLOW_SECOND_COORDINATOR set (for tests only)");
    // Held for the coordinator's lifetime: the deployment knows it serves.
    const bikeofc::protocol::CoordinatorPresence presence(
        options.deployment, bikeofc::protocol::announcement_of_this_process(options.database_path),
        std::chrono::milliseconds(static_cast<long long>(presence_listen * 1000)), refuse_second);
    bikeofc::protocol::log_line("coordinator", "the only coordinator of " +
                                                   options.deployment.describe() + ": " +
                                                   bikeofc::protocol::describe(presence.self()));
    std::optional<bikeofc::protocol::ChildProcess> dashboard;
    if (http_port >= 0) {
      const auto& deployment = options.deployment;
      std::vector<std::string> environment;
      if (!deployment.dds_uri.empty())
        environment.push_back("CYCLONEDDS_URI=" + deployment.dds_uri);
      dashboard.emplace(
          std::vector<std::string>{bikeofc::protocol::service_binary_path("bikeofc"), "dashboard",
                                   "--db", options.database_path, "--deployment", deployment.name,
                                   "--domain", std::to_string(deployment.domain), "--port",
                                   std::to_string(http_port), "--bind", http_bind},
          "", environment, SIGTERM);
    }
    bikeofc::coordinator::run_coordinator(options, stop_requested);
  } catch (const std::exception& error) {
    bikeofc::protocol::log_line("coordinator", std::string("fatal: ") + error.what());
    return 1;
  }
  return 0;
}
