// What the dashboard refuses (issue 28, docs/DASHBOARD.md "Security"): a cross-site POST
// (CSRF: a text/plain form needs no preflight), a Host of another name (DNS rebinding), a body
// over the size limit (refused from its Content-Length, unread), a header line of hundreds of
// megabytes (cut off at the request's byte limit), and clients that hold
// connections open (30 sending their headers a byte at a time leave it answering; they are
// dropped at the request deadline; connections over the limit are closed at once). Real
// sockets on loopback, over a source written for the test.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "bikeofc/dashboard/dashboard_server.hpp"

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

class CancelCountingSource : public bikeofc::dashboard::DashboardSource {
 public:
  json experiments() override { return json::array({{{"id", 1}, {"status", "running"}}}); }
  json workers() override { return json::array(); }
  json failures() override { return {{"failed_jobs", json::array()}, {"stuck_jobs", nullptr}}; }
  std::optional<json> points(std::int64_t) override { return std::nullopt; }
  std::vector<std::string> kind_views() const override { return {"thresholds", "boundaries"}; }
  std::optional<json> kind_view(const std::string&, std::int64_t) override { return std::nullopt; }
  std::optional<std::string> read_only_reason() const override { return std::nullopt; }
  json cancel(std::int64_t id) override {
    ++cancels;
    return {{"cancelled", id}};
  }
  std::atomic<int> cancels{0};
};

/// A TCP connection to 127.0.0.1:port, closed on destruction.
class RawConnection {
 public:
  explicit RawConnection(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  }
  ~RawConnection() { ::close(fd_); }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;
  bool connected() const { return connected_; }
  /// A send that cannot go on for `timeout` (the server reads no more) fails.
  void set_send_timeout(milliseconds timeout) {
    timeval value{0, static_cast<suseconds_t>(timeout.count() * 1000)};
    setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &value, sizeof value);
  }
  bool send(const std::string& text) {
    return ::send(fd_, text.data(), text.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(text.size());
  }
  /// What arrives within `timeout`, until the server closes or `timeout` passes.
  std::string receive(milliseconds timeout) {
    std::string text;
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      pollfd poll_fd{fd_, POLLIN, 0};
      const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now()).count();
      if (::poll(&poll_fd, 1, static_cast<int>(std::max<long long>(left, 0))) <= 0) break;
      char buffer[4096];
      const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
      if (n <= 0) {
        closed_ = true;
        break;
      }
      text.append(buffer, static_cast<std::size_t>(n));
    }
    return text;
  }
  /// True once the server has closed the connection (seen within `timeout`).
  bool closed_by_server(milliseconds timeout) {
    receive(timeout);
    return closed_;
  }

 private:
  int fd_;
  bool connected_ = false;
  bool closed_ = false;
};

class DashboardSecurityTest : public ::testing::Test {
 protected:
  void start(bikeofc::dashboard::DashboardLimits limits = {}) {
    server_ = std::make_unique<bikeofc::dashboard::DashboardServer>(source_, "127.0.0.1", 0,
                                                                    std::move(limits));
    thread_ = std::thread([this] { server_->serve(); });
    host_ = "127.0.0.1:" + std::to_string(server_->port());
    httplib::Client client("127.0.0.1", server_->port());
    for (int i = 0; i < 100 && !client.Get("/api/experiments"); ++i)
      std::this_thread::sleep_for(milliseconds(20));
  }
  void TearDown() override {
    if (!server_) return;
    server_->stop();
    thread_.join();
  }
  /// One request on a connection of its own; the answer's status line and body.
  std::string request(const std::string& text) {
    RawConnection connection(server_->port());
    EXPECT_TRUE(connection.connected());
    EXPECT_TRUE(connection.send(text));
    return connection.receive(milliseconds(3000));
  }
  CancelCountingSource source_;
  std::unique_ptr<bikeofc::dashboard::DashboardServer> server_;
  std::thread thread_;
  std::string host_;
};

TEST_F(DashboardSecurityTest, ACrossSiteFormPostIsRefusedAndASameOriginOneIsNot) {
  start();
  // What a form on another site sends: text/plain, no preflight, the attacker's Origin.
  const std::string forged =
      request("POST /api/experiments/1/cancel HTTP/1.1\r\nHost: " + host_ +
              "\r\nOrigin: http://evil.example\r\nContent-Type: text/plain\r\nContent-Length: 3\r\n"
              "Connection: close\r\n\r\nx=1");
  EXPECT_TRUE(forged.starts_with("HTTP/1.1 403")) << forged;
  EXPECT_NE(forged.find("cross-site request refused: Origin http://evil.example"),
            std::string::npos)
      << forged;
  const std::string fetch_metadata =
      request("POST /api/experiments/1/cancel HTTP/1.1\r\nHost: " + host_ +
              "\r\nSec-Fetch-Site: cross-site\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
  EXPECT_TRUE(fetch_metadata.starts_with("HTTP/1.1 403")) << fetch_metadata;
  const std::string null_origin =
      request("POST /api/experiments/1/cancel HTTP/1.1\r\nHost: " + host_ +
              "\r\nOrigin: null\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
  EXPECT_TRUE(null_origin.starts_with("HTTP/1.1 403")) << null_origin;
  EXPECT_EQ(source_.cancels.load(), 0) << "a refused request reached the source";
  // The page's own POST (same origin), and a script's (no Origin at all).
  const std::string own =
      request("POST /api/experiments/1/cancel HTTP/1.1\r\nHost: " + host_ + "\r\nOrigin: http://" +
              host_ + "\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
  EXPECT_TRUE(own.starts_with("HTTP/1.1 200")) << own;
  const std::string script = request("POST /api/experiments/1/cancel HTTP/1.1\r\nHost: " + host_ +
                                     "\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
  EXPECT_TRUE(script.starts_with("HTTP/1.1 200")) << script;
  EXPECT_EQ(source_.cancels.load(), 2);
}

TEST_F(DashboardSecurityTest, ARebindingHostIsRefusedAndLocalNamesAreNot) {
  bikeofc::dashboard::DashboardLimits limits;
  limits.allowed_hosts = {"dashboard.lab"};
  start(limits);
  const std::string port = std::to_string(server_->port());
  // A page of evil.example whose name now points at 127.0.0.1: its requests carry its name.
  for (const std::string method : {"GET /api/experiments", "POST /api/experiments/1/cancel"}) {
    const std::string rebound = request(method + " HTTP/1.1\r\nHost: evil.example:" + port +
                                        "\r\nOrigin: http://evil.example:" + port +
                                        "\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
    EXPECT_TRUE(rebound.starts_with("HTTP/1.1 403")) << rebound;
    EXPECT_NE(rebound.find("Host evil.example:" + port + " is not a name of this dashboard"),
              std::string::npos)
        << rebound;
  }
  const std::string no_host = request("GET /api/experiments HTTP/1.0\r\n\r\n");
  EXPECT_TRUE(no_host.starts_with("HTTP/1.1 400")) << no_host;
  EXPECT_EQ(source_.cancels.load(), 0);
  for (const std::string& host : {"127.0.0.1:" + port, "localhost:" + port, "[::1]:" + port,
                                  std::string("LOCALHOST"), "dashboard.lab:" + port}) {
    const std::string answer =
        request("GET /api/experiments HTTP/1.1\r\nHost: " + host + "\r\nConnection: close\r\n\r\n");
    EXPECT_TRUE(answer.starts_with("HTTP/1.1 200")) << host << ": " << answer;
  }
}

TEST_F(DashboardSecurityTest, ALargeBodyIsRefusedFromItsLengthWithoutBeingRead) {
  start();
  RawConnection connection(server_->port());
  // 600 MB announced, none sent: the answer must come without waiting for it.
  ASSERT_TRUE(connection.send("POST /api/experiments/1/cancel HTTP/1.1\r\nHost: " + host_ +
                              "\r\nContent-Length: 600000000\r\n\r\n"));
  const auto sent = Clock::now();
  const std::string answer = connection.receive(milliseconds(2000));
  EXPECT_TRUE(answer.starts_with("HTTP/1.1 413")) << answer;
  EXPECT_LT(Clock::now() - sent, milliseconds(1500)) << "the connection stayed open for the body";
  const std::string chunked =
      request("POST /api/experiments/1/cancel HTTP/1.1\r\nHost: " + host_ +
              "\r\nTransfer-Encoding: chunked\r\nConnection: close\r\n\r\n100000\r\n");
  EXPECT_TRUE(chunked.starts_with("HTTP/1.1 411")) << chunked;
  EXPECT_EQ(source_.cancels.load(), 0);
}

/// The peak resident memory of this process [MB] (VmHWM).
double peak_rss_megabytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.starts_with("VmHWM:")) return std::stod(line.substr(6)) / 1024.0;
  }
  return -1;
}

TEST_F(DashboardSecurityTest, AHeaderOfHundredsOfMegabytesIsCutOffNotStored) {
  start();
  const double peak_before = peak_rss_megabytes();
  RawConnection connection(server_->port());
  // Once cut off, the server reads no more; the client learns of the reset only at its next
  // retransmission, which can be a minute later: a send that stalls for 0.5 s counts as cut.
  connection.set_send_timeout(milliseconds(500));
  ASSERT_TRUE(connection.send("GET /api/experiments HTTP/1.1\r\nHost: " + host_ + "\r\nX-Big: "));
  // httplib 0.11 reads a header line of any length into memory: 200 MB took 400 MB.
  const std::string megabyte(1 << 20, 'a');
  int sent = 0;
  while (sent < 200 && connection.send(megabyte)) ++sent;
  std::cout << "sent " << sent << " MB of one header line before the server cut it off\n";
  EXPECT_LT(sent, 200);
  EXPECT_LT(peak_rss_megabytes(), peak_before + 50) << "MB; before: " << peak_before;
  httplib::Client client("127.0.0.1", server_->port());
  const auto answer = client.Get("/api/experiments");
  ASSERT_TRUE(answer);
  EXPECT_EQ(answer->status, 200);
}

TEST_F(DashboardSecurityTest, ThirtySlowClientsDoNotBlockTheDashboardAndAreDroppedAtTheDeadline) {
  bikeofc::dashboard::DashboardLimits limits;
  limits.request_deadline = milliseconds(3000);
  start(limits);
  // 30 clients that send their request head a byte every 200 ms (each read well within the
  // read timeout): before the connection guard they held every thread of httplib's pool.
  std::vector<std::unique_ptr<RawConnection>> slow;
  for (int i = 0; i < 30; ++i) {
    slow.push_back(std::make_unique<RawConnection>(server_->port()));
    ASSERT_TRUE(slow.back()->connected());
  }
  const std::string head = "GET /api/experiments HTTP/1.1\r\nHost: " + host_ + "\r\nX-Slow: ";
  std::atomic<bool> stop{false};
  std::thread trickle([&] {
    for (std::size_t i = 0; !stop.load(); ++i) {
      for (auto& connection : slow)
        connection->send(std::string(1, i < head.size() ? head[i] : 'a'));
      std::this_thread::sleep_for(milliseconds(200));
    }
  });
  std::this_thread::sleep_for(milliseconds(500));
  httplib::Client client("127.0.0.1", server_->port());
  client.set_connection_timeout(std::chrono::seconds(1));
  client.set_read_timeout(std::chrono::seconds(1));
  for (int i = 0; i < 5; ++i) {
    const auto asked = Clock::now();
    const auto answer = client.Get("/api/experiments");
    ASSERT_TRUE(answer) << "request " << i << " unanswered beside 30 slow clients";
    EXPECT_EQ(answer->status, 200);
    EXPECT_LT(Clock::now() - asked, milliseconds(1000)) << "request " << i;
    std::this_thread::sleep_for(milliseconds(200));
  }
  // Each slow client is dropped once its request has taken the deadline (3 s here).
  std::size_t dropped = 0;
  for (auto& connection : slow) dropped += connection->closed_by_server(milliseconds(4000)) ? 1 : 0;
  stop = true;
  trickle.join();
  EXPECT_EQ(dropped, slow.size());
}

TEST_F(DashboardSecurityTest, ConnectionsOverTheLimitAreClosedAtOnce) {
  bikeofc::dashboard::DashboardLimits limits;
  limits.max_connections = 10;
  start(limits);
  std::vector<std::unique_ptr<RawConnection>> idle;
  for (int i = 0; i < 10; ++i) idle.push_back(std::make_unique<RawConnection>(server_->port()));
  std::this_thread::sleep_for(milliseconds(300));
  RawConnection over(server_->port());
  ASSERT_TRUE(over.connected());
  EXPECT_TRUE(over.closed_by_server(milliseconds(1000))) << "the 11th connection stays open";
  idle.clear();  // closed by the client: room again
  std::this_thread::sleep_for(milliseconds(300));
  httplib::Client client("127.0.0.1", server_->port());
  const auto answer = client.Get("/api/experiments");
  ASSERT_TRUE(answer);
  EXPECT_EQ(answer->status, 200);
}

}  // namespace
