// `bikeofc dashboard [--db FILE] [--deployment NAME] [--domain N] [--port N] [--bind ADDR]`:
// the live web dashboard (dashboard/, docs/DASHBOARD.md) on http://ADDR:PORT/. With --db
// alone it reads that database, read-only (progress, failures, figures; no rate, workers or
// cancel, as `status --db`); otherwise it asks the deployment's coordinator, as `status` does,
// and reads for the figures --db or, without it, the coordinator's own database as the
// coordinator announces it (coordinator_database). With no deployment named and no --db it
// reads ./bikeofc.db (the database `bikeofc run` writes by default) when there is one, else
// says what to pass. Port 0 picks a
// free port; the URL is printed on the first line. Loopback only unless --bind says otherwise:
// the dashboard has no authentication. It answers only requests whose Host is an IP address,
// localhost, this host's name or a name given with --allow-host (DNS rebinding), refuses
// cross-site POSTs, large bodies, slow requests and connections over its limit
// (dashboard_server.hpp). Stops on SIGINT or SIGTERM (exit 0).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "bikeofc/dashboard/dashboard_server.hpp"
#include "bikeofc/protocol/coordinator_presence.hpp"
#include "bikeofc/protocol/deployment_options.hpp"
#include "bikeofc/protocol/process_identity.hpp"
#include "commands.hpp"
#include "dashboard_sources.hpp"

namespace bikeofc::cli {
namespace {

std::atomic<bool> stop_requested{false};
extern "C" void request_dashboard_stop(int) { stop_requested = true; }

struct DashboardOptions {
  std::string database_path;
  protocol::DeploymentOptions deployment;
  int port = 8470;
  std::string bind_address = "127.0.0.1";
  double timeout = 5.0;
  std::vector<std::string> allowed_hosts;  // --allow-host
};

/// The database `bikeofc run` writes when given no --db.
constexpr const char* kRunDatabase = "bikeofc.db";

/// The figures' database when --db is not given, or why there is none (`how`: where it was
/// found, or what to pass instead).
struct FoundDatabase {
  std::optional<std::string> path;
  std::string how;
};

/// `path` as the process `pid` of this host sees it: a relative path against its working
/// directory (/proc/PID/cwd), when that can be read and the file is there.
std::optional<std::string> seen_by(std::int64_t pid, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path file = fs::path(path).is_absolute()
                            ? fs::path(path)
                            : fs::path("/proc") / std::to_string(pid) / "cwd" / path;
  const fs::path found = fs::canonical(file, error);
  if (error || !fs::is_regular_file(found, error)) return std::nullopt;
  return found.string();
}

/// The coordinator's database, as its announcement names it (coordinator_presence.hpp): on
/// this host, read from where the coordinator has it; else BIKEOFC_DATABASE (the deployment's
/// environment file, deploy/bikeofc.env, when this is the coordinator's host).
FoundDatabase coordinator_database(const protocol::Deployment& deployment,
                                   std::chrono::milliseconds listen) {
  const std::string give = "give the dashboard --db FILE (the coordinator's --db) for the figures";
  std::vector<protocol::CoordinatorAnnouncement> heard;
  {
    protocol::Participant participant(deployment);
    protocol::CoordinatorWatch watch(participant);
    const auto deadline = std::chrono::steady_clock::now() + listen;
    while ((heard = watch.live()).empty() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (heard.size() == 1) {
    const protocol::CoordinatorAnnouncement& coordinator = heard.front();
    if (coordinator.host == protocol::host_name()) {
      if (auto path = seen_by(coordinator.pid, coordinator.database_path))
        return {path, "database " + *path + " as its coordinator announces it"};
      return {std::nullopt, "no database: the coordinator's " + coordinator.database_path +
                                " (pid " + std::to_string(coordinator.pid) +
                                ") cannot be read from here; " + give};
    }
    return {std::nullopt, "no database: the coordinator keeps " + coordinator.database_path +
                              " on host " + coordinator.host + "; run the dashboard there, or " +
                              give + " (a copy)"};
  }
  if (const char* configured = std::getenv("BIKEOFC_DATABASE")) {
    std::error_code error;
    if (std::filesystem::is_regular_file(configured, error))
      return {std::string(configured),
              std::string("database ") + configured + " (BIKEOFC_DATABASE)"};
  }
  if (heard.empty())
    return {std::nullopt, "no database: no coordinator of the deployment answered within " +
                              std::to_string(listen.count() / 1000.0).substr(0, 3) + " s; " + give};
  return {std::nullopt, "no database: " + std::to_string(heard.size()) +
                            " coordinators announce themselves; " + give};
}

void serve_dashboard(DashboardOptions options, bool ask_coordinator) {
  std::unique_ptr<dashboard::DashboardSource> source;
  std::string describe;
  // Nothing named: the database of a `bikeofc run` here, or what to pass.
  std::optional<protocol::Deployment> resolved;
  if (ask_coordinator && options.database_path.empty() && options.deployment.name.empty() &&
      options.deployment.domain < 0) {
    try {
      resolved = protocol::resolve_deployment(options.deployment);
    } catch (const std::invalid_argument& no_deployment) {
      std::error_code error;
      if (!std::filesystem::is_regular_file(kRunDatabase, error))
        throw UsageError(std::string("no database and no deployment: give --db FILE (the "
                                     "database of `bikeofc run --db FILE`, ") +
                         kRunDatabase + " by default, or of `bikeofc-coordinator --db FILE`), " +
                         "or the coordinator's deployment: " + no_deployment.what());
      options.database_path = kRunDatabase;
      ask_coordinator = false;
    }
  }
  if (ask_coordinator) {
    const protocol::Deployment deployment =
        resolved ? *resolved : protocol::resolve_deployment(options.deployment);
    describe = deployment.describe();
    std::optional<std::string> database;
    if (!options.database_path.empty()) {
      database = options.database_path;
    } else {
      const FoundDatabase found = coordinator_database(
          deployment, std::chrono::milliseconds(static_cast<long long>(options.timeout * 1000)));
      database = found.path;
      describe += ", " + found.how;
    }
    source = std::make_unique<CoordinatorDashboardSource>(
        deployment, database,
        std::chrono::milliseconds(static_cast<long long>(options.timeout * 1000)));
  } else {
    describe = "database " + options.database_path + ", read-only" +
               (options.database_path == kRunDatabase ? " (bikeofc run's default)" : "");
    source = std::make_unique<DatabaseDashboardSource>(options.database_path);
  }
  dashboard::DashboardLimits limits;
  limits.allowed_hosts = options.allowed_hosts;
  dashboard::DashboardServer server(*source, options.bind_address, options.port, limits);
  std::cout << "dashboard: " << server.url() << " (" << describe << "); Ctrl-C stops it"
            << std::endl;
  std::signal(SIGINT, request_dashboard_stop);
  std::signal(SIGTERM, request_dashboard_stop);
  std::thread watcher([&server] {
    while (!stop_requested.load()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.stop();
  });
  server.serve();
  stop_requested = true;  // serve() also ends when the server fails
  watcher.join();
}

}  // namespace

void register_dashboard_command(CLI::App& app) {
  auto options = std::make_shared<DashboardOptions>();
  CLI::App* command = app.add_subcommand(
      "dashboard", "Live web dashboard of experiments, workers, failures and figures");
  command->add_option("--db", options->database_path,
                      "Result database: alone, read it (read-only, no coordinator); with "
                      "--deployment or --domain, the coordinator's, for the figures (default: "
                      "the one the coordinator announces; with no deployment, ./bikeofc.db)");
  const auto deployment = protocol::add_deployment_options(*command, options->deployment);
  command->add_option("--port", options->port, "TCP port (0: a free one; the URL is printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  command
      ->add_option("--bind", options->bind_address,
                   "Address to listen on (the dashboard has no authentication: keep it local "
                   "or behind a proxy that has)")
      ->capture_default_str();
  command->add_option("--allow-host", options->allowed_hosts,
                      "A host name the browser may use for the dashboard (as the Host header) "
                      "besides IP addresses, localhost and this host's name; repeatable");
  command->add_option("--timeout", options->timeout, "Seconds to wait for the coordinator")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  command->callback([options, deployment] {
    const bool named_deployment =
        deployment.deployment->count() > 0 || deployment.domain->count() > 0;
    serve_dashboard(*options, named_deployment || options->database_path.empty());
  });
}

}  // namespace bikeofc::cli
