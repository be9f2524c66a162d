#pragma once
// The dashboard's HTTP server: the page at / and the JSON endpoints over a DashboardSource
// (docs/DASHBOARD.md lists them):
//   GET  /api/experiments                 {"experiments": [...], "read_only": reason or null}
//   GET  /api/workers                     {"workers": [...] or null}
//   GET  /api/failures                    {"failed_jobs": [...], "stuck_jobs": [...] or null}
//   GET  /api/experiments/ID              {"experiment": {...}, "spec": {...}, "conventions":
//   "..."} GET  /api/experiments/ID/results.csv  `bikeofc results ID --format csv`, as a download
//   GET  /api/experiments/ID/points       {"experiment": {...}, "points": [...]}
//   GET  /api/experiments/ID/VIEW         a kind's own view, one per DashboardSource::kind_views()
//                                         ("thresholds", "boundaries"): {"experiment": {...}, ...}
//   POST /api/experiments/ID/cancel       the coordinator's reply; 403 when read-only
// Errors are {"error": "..."}: 404 unknown experiment, 400 refused request (cancel of an
// experiment that is not running, thresholds of one that has none), 503 the source
// failed (no coordinator answers, the database cannot be read).
// What it refuses (docs/DASHBOARD.md, "Security"): a Host that is not an IP address, localhost,
// this host's name or an allowed name (DNS rebinding); a POST whose Origin is another site's
// (CSRF); bodies over the size limit; requests not in within the request deadline; connections
// over the limit (DashboardLimits).

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "bikeofc/dashboard/dashboard_source.hpp"

namespace bikeofc::dashboard {

struct DashboardLimits {
  /// Names Host may carry besides IP addresses, localhost and this host's name.
  std::vector<std::string> allowed_hosts;
  std::size_t max_body_bytes = 64 * 1024;             // the endpoints take no body at all
  std::size_t max_head_bytes = 64 * 1024;             // a request's line and headers
  std::size_t max_connections = 48;                   // open at once; more are closed at once
  std::chrono::milliseconds read_timeout{5000};       // each read of a request
  std::chrono::milliseconds request_deadline{10000};  // a whole request, head and body
};

class DashboardServer {
 public:
  /// Binds `bind_address`:`port` (port 0: a free port, see port()).
  /// @throws std::runtime_error if it cannot bind.
  DashboardServer(DashboardSource& source, const std::string& bind_address, int port,
                  DashboardLimits limits = {});
  ~DashboardServer();
  DashboardServer(const DashboardServer&) = delete;
  DashboardServer& operator=(const DashboardServer&) = delete;

  int port() const;
  /// http://ADDRESS:PORT/ (a wildcard address shown as the loopback one).
  std::string url() const;
  /// Serves requests until stop() (from another thread or a signal's watcher).
  void serve();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bikeofc::dashboard
