// `bikeofc dashboard [--db FILE] [--deployment NAME] [--domain N] [--port N] [--bind ADDR]`:
// the live web dashboard (dashboard/, docs/DASHBOARD.md) on http://ADDR:PORT/. With --db
// alone it reads that database, read-only (progress, failures, figures; no rate, workers or
// cancel, as `status --db`); otherwise it asks the deployment's coordinator, as `status` does,
// and reads --db, when given, for the per-point figures. Port 0 picks a
// free port; the URL is printed on the first line. Loopback only unless --bind says otherwise:
// the dashboard has no authentication. It answers only requests whose Host is an IP address,
// localhost, this host's name or a name given with --allow-host (DNS rebinding), refuses
// cross-site POSTs, large bodies, slow requests and connections over its limit
// (dashboard_server.hpp). Stops on SIGINT or SIGTERM (exit 0).

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "bikeofc/dashboard/dashboard_server.hpp"
#include "bikeofc/protocol/deployment_options.hpp"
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

void serve_dashboard(const DashboardOptions& options, bool ask_coordinator) {
  std::unique_ptr<dashboard::DashboardSource> source;
  std::string describe;
  if (ask_coordinator) {
    const protocol::Deployment deployment = protocol::resolve_deployment(options.deployment);
    describe = deployment.describe();
    std::optional<std::string> database;
    if (!options.database_path.empty()) database = options.database_path;
    source = std::make_unique<CoordinatorDashboardSource>(
        deployment, database,
        std::chrono::milliseconds(static_cast<long long>(options.timeout * 1000)));
  } else {
    describe = "database " + options.database_path + ", read-only";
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
                      "--deployment or --domain, the coordinator's, for the figures");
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
