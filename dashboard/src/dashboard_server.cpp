#include "bikeofc/dashboard/dashboard_server.hpp"

#include <httplib.h>

#include <mutex>
#include <stdexcept>

#include "connection_guard.hpp"
#include "dashboard_page.hpp"
#include "request_checks.hpp"

namespace bikeofc::dashboard {
namespace {

using nlohmann::json;

void send_json(httplib::Response& response, int status, const json& body) {
  response.status = status;
  // Polled every 2 s: never a cached answer.
  response.set_header("Cache-Control", "no-store");
  response.set_content(body.dump(), "application/json");
}

void send_error(httplib::Response& response, int status, const std::string& message) {
  send_json(response, status, json{{"error", message}});
}

/// `handler` with the connection guard told when its request is in (the logger tells it when
/// the response is out).
httplib::Server::Handler guarded(httplib::Server::Handler handler) {
  return
      [handler = std::move(handler)](const httplib::Request& request, httplib::Response& response) {
        ConnectionGuard::request_read();
        handler(request, response);
      };
}

std::optional<std::string> header(const httplib::Request& request, const char* name) {
  if (!request.has_header(name)) return std::nullopt;
  return request.get_header_value(name);
}

}  // namespace

struct DashboardServer::Impl {
  DashboardSource& source;
  std::mutex source_mutex;  // one source call at a time (DashboardSource)
  httplib::Server server;
  std::string bind_address;
  int port = 0;
  DashboardLimits limits;
  std::vector<std::string> host_names;

  Impl(DashboardSource& s, DashboardLimits l)
      : source(s), limits(std::move(l)), host_names(allowed_host_names(limits.allowed_hosts)) {}

  /// Refuses, from the headers alone and before any body is read, what request_checks.hpp
  /// says; the connection is then closed.
  httplib::Server::HandlerResponse check(const httplib::Request& request,
                                         httplib::Response& response) {
    const RequestHeaders headers{request.method,
                                 header(request, "Host"),
                                 header(request, "Origin"),
                                 header(request, "Sec-Fetch-Site"),
                                 header(request, "Content-Length"),
                                 request.has_header("Transfer-Encoding")};
    const auto refusal = refuse_request(headers, host_names, limits.max_body_bytes);
    if (!refusal) return httplib::Server::HandlerResponse::Unhandled;
    send_error(response, refusal->status, refusal->message);
    response.set_header("Connection", "close");  // and so closed once written (the logger)
    return httplib::Server::HandlerResponse::Handled;
  }

  /// Runs `answer` on the source under the lock and sends its JSON; maps the source's
  /// exceptions to statuses (std::invalid_argument: a request the source refuses).
  template <class Answer>
  void respond(httplib::Response& response, Answer&& answer) {
    try {
      std::lock_guard lock(source_mutex);
      answer();
    } catch (const std::invalid_argument& error) {
      send_error(response, 400, error.what());
    } catch (const std::exception& error) {
      send_error(response, 503, error.what());
    }
  }

  void add_routes() {
    server.Get("/", guarded([](const httplib::Request&, httplib::Response& response) {
                 response.set_header("Cache-Control", "no-store");
                 response.set_content(std::string(dashboard_page()), "text/html; charset=utf-8");
               }));
    server.Get("/api/experiments",
               guarded([this](const httplib::Request&, httplib::Response& response) {
                 respond(response, [&] {
                   const auto reason = source.read_only_reason();
                   send_json(response, 200,
                             json{{"experiments", source.experiments()},
                                  {"read_only", reason ? json(*reason) : json(nullptr)}});
                 });
               }));
    server.Get(
        "/api/workers", guarded([this](const httplib::Request&, httplib::Response& response) {
          respond(response, [&] { send_json(response, 200, json{{"workers", source.workers()}}); });
        }));
    server.Get("/api/failures",
               guarded([this](const httplib::Request&, httplib::Response& response) {
                 respond(response, [&] { send_json(response, 200, source.failures()); });
               }));
    // One experiment's view: a 404 for an unknown id.
    const auto experiment_view = [this](const std::string& pattern, auto view) {
      server.Get(pattern, guarded([this, view](const httplib::Request& request,
                                               httplib::Response& response) {
                   respond(response, [&] {
                     const std::int64_t id = std::stoll(request.matches[1]);
                     if (auto answer = view(source, id)) {
                       send_json(response, 200, *answer);
                     } else {
                       send_error(response, 404, "no experiment " + std::to_string(id));
                     }
                   });
                 }));
    };
    experiment_view(R"(/api/experiments/(\d+))",
                    [](DashboardSource& s, std::int64_t id) { return s.about(id); });
    // The CSV of `bikeofc results ID --format csv`, saved under a name that says what it is.
    server.Get(R"(/api/experiments/(\d+)/results\.csv)",
               guarded([this](const httplib::Request& request, httplib::Response& response) {
                 respond(response, [&] {
                   const std::int64_t id = std::stoll(request.matches[1]);
                   const auto csv = source.results_csv(id);
                   if (!csv) {
                     send_error(response, 404, "no experiment " + std::to_string(id));
                     return;
                   }
                   response.set_header("Cache-Control", "no-store");
                   response.set_header("Content-Disposition", "attachment; filename=\"experiment-" +
                                                                  std::to_string(id) + ".csv\"");
                   response.set_content(*csv, "text/csv; charset=utf-8");
                 });
               }));
    experiment_view(R"(/api/experiments/(\d+)/points)",
                    [](DashboardSource& s, std::int64_t id) { return s.points(id); });
    // The kinds' own views (a threshold experiment's thresholds, a boundary experiment's
    // boundaries), as the source names them.
    for (const std::string& view : source.kind_views()) {
      experiment_view(
          R"(/api/experiments/(\d+)/)" + view,
          [view](DashboardSource& s, std::int64_t id) { return s.kind_view(view, id); });
    }
    server.Post(R"(/api/experiments/(\d+)/cancel)",
                guarded([this](const httplib::Request& request, httplib::Response& response) {
                  respond(response, [&] {
                    if (const auto reason = source.read_only_reason()) {
                      send_error(response, 403, *reason);
                      return;
                    }
                    send_json(response, 200, source.cancel(std::stoll(request.matches[1])));
                  });
                }));
  }
};

DashboardServer::DashboardServer(DashboardSource& source, const std::string& bind_address, int port,
                                 DashboardLimits limits)
    : impl_(std::make_unique<Impl>(source, std::move(limits))) {
  impl_->bind_address = bind_address;
  Impl& impl = *impl_;
  impl.server.set_pre_routing_handler(
      [&impl](const httplib::Request& request, httplib::Response& response) {
        return impl.check(request, response);
      });
  // httplib calls its logger once a response is written: the next request's clock starts, or,
  // for a response that says so (a refusal), the connection ends.
  impl.server.set_logger([](const httplib::Request&, const httplib::Response& response) {
    if (response.get_header_value("Connection") == "close") {
      ConnectionGuard::end_connection();
    } else {
      ConnectionGuard::response_sent();
    }
  });
  impl.server.set_payload_max_length(impl.limits.max_body_bytes);
  impl.server.set_read_timeout(impl.limits.read_timeout);
  impl.server.set_write_timeout(impl.limits.read_timeout);
  impl.server.set_keep_alive_timeout(std::max<time_t>(
      1, std::chrono::duration_cast<std::chrono::seconds>(impl.limits.read_timeout).count()));
  // Called by listen_after_bind, once the port is known; httplib owns and deletes it.
  impl.server.new_task_queue = [&impl] {
    return new ConnectionGuard(impl.port, impl.limits.max_connections, impl.limits.request_deadline,
                               impl.limits.max_head_bytes + impl.limits.max_body_bytes);
  };
  // httplib's default also sets SO_REUSEPORT, with which a second dashboard on a port in use
  // binds too and takes half the requests; SO_REUSEADDR alone only allows a quick restart.
  impl_->server.set_socket_options([](socket_t socket) {
    int yes = 1;
    setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  impl_->add_routes();
  if (port == 0) {
    impl_->port = impl_->server.bind_to_any_port(bind_address);
  } else if (impl_->server.bind_to_port(bind_address, port)) {
    impl_->port = port;
  } else {
    impl_->port = -1;
  }
  if (impl_->port <= 0) {
    throw std::runtime_error("dashboard: cannot listen on " + bind_address + ":" +
                             std::to_string(port) + " (in use, or not an address of this host)");
  }
}

DashboardServer::~DashboardServer() { stop(); }

int DashboardServer::port() const { return impl_->port; }

std::string DashboardServer::url() const {
  const std::string& address = impl_->bind_address;
  const std::string host = address == "0.0.0.0"                     ? "127.0.0.1"
                           : address == "::"                        ? "[::1]"
                           : address.find(':') != std::string::npos ? "[" + address + "]"
                                                                    : address;
  return "http://" + host + ":" + std::to_string(impl_->port) + "/";
}

void DashboardServer::serve() { impl_->server.listen_after_bind(); }

void DashboardServer::stop() { impl_->server.stop(); }

}  // namespace bikeofc::dashboard
