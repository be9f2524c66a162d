#include "connection_guard.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tcp_bytes.hpp"

namespace bikeofc::dashboard {

using Clock = std::chrono::steady_clock;

struct ConnectionGuard::Connection {
  unsigned long inode = 0;
  int socket = -1;  // a duplicate: shutting it down ends httplib's reads of the original
  std::atomic<bool> reading{true};
  std::atomic<Clock::rep> since{Clock::now().time_since_epoch().count()};
  std::atomic<std::uint64_t> bytes_before{0};  // received before the current request
  bool shut = false;                           // under the guard's mutex

  ~Connection() {
    if (socket >= 0) ::close(socket);
  }
  void shut_down() {
    if (!shut) ::shutdown(socket, SHUT_RDWR);
    shut = true;
  }
};

namespace {

thread_local std::atomic<bool>* current_reading = nullptr;
thread_local std::atomic<Clock::rep>* current_since = nullptr;
thread_local std::atomic<std::uint64_t>* current_bytes_before = nullptr;
thread_local int current_socket = -1;

/// The inode of the socket behind descriptor `fd`, or 0 for anything else.
unsigned long socket_inode(const std::filesystem::path& fd_link) {
  std::error_code error;
  const std::string target = std::filesystem::read_symlink(fd_link, error).string();
  if (error || !target.starts_with("socket:[")) return 0;
  return std::strtoul(target.c_str() + 8, nullptr, 10);
}

/// True for a connected TCP socket whose local port is `port`.
bool accepted_on(int fd, int port) {
  sockaddr_storage local{};
  socklen_t length = sizeof local;
  if (getsockname(fd, reinterpret_cast<sockaddr*>(&local), &length) != 0) return false;
  int local_port = -1;
  if (local.ss_family == AF_INET) {
    local_port = ntohs(reinterpret_cast<const sockaddr_in&>(local).sin_port);
  } else if (local.ss_family == AF_INET6) {
    local_port = ntohs(reinterpret_cast<const sockaddr_in6&>(local).sin6_port);
  }
  if (local_port != port) return false;
  sockaddr_storage peer{};
  length = sizeof peer;
  return getpeername(fd, reinterpret_cast<sockaddr*>(&peer), &length) == 0;  // not the listener
}

}  // namespace

ConnectionGuard::ConnectionGuard(int port, std::size_t max_connections,
                                 std::chrono::milliseconds request_deadline,
                                 std::uint64_t max_request_bytes)
    : port_(port),
      max_connections_(max_connections),
      request_deadline_(request_deadline),
      max_request_bytes_(max_request_bytes),
      // Beyond the limit, so that a connection to be refused never waits for a thread.
      pool_(max_connections + 8),
      watchdog_([this] { watch(); }) {}

ConnectionGuard::~ConnectionGuard() { shutdown(); }

std::shared_ptr<ConnectionGuard::Connection> ConnectionGuard::adopt_new_socket() {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd", error)) {
    const unsigned long inode = socket_inode(entry.path());
    if (inode == 0 || open_.contains(inode)) continue;
    const int fd = std::atoi(entry.path().filename().c_str());
    if (!accepted_on(fd, port_)) continue;
    auto connection = std::make_shared<Connection>();
    connection->inode = inode;
    connection->socket = ::dup(fd);
    if (connection->socket < 0) return nullptr;
    open_.emplace(inode, connection);
    return connection;
  }
  return nullptr;
}

void ConnectionGuard::enqueue(std::function<void()> serve_connection) {
  std::shared_ptr<Connection> connection;
  {
    std::lock_guard lock(mutex_);
    connection = adopt_new_socket();
    // Over the limit: closed before a byte is read (httplib's first read sees the end).
    if (connection && open_.size() > max_connections_) connection->shut_down();
  }
  pool_.enqueue([this, connection, serve = std::move(serve_connection)] {
    if (connection) {
      current_reading = &connection->reading;
      current_since = &connection->since;
      current_bytes_before = &connection->bytes_before;
      current_socket = connection->socket;
    }
    serve();
    current_reading = nullptr;
    current_since = nullptr;
    current_bytes_before = nullptr;
    current_socket = -1;
    if (connection) {
      std::lock_guard lock(mutex_);
      open_.erase(connection->inode);
    }
  });
}

void ConnectionGuard::request_read() {
  if (current_reading) current_reading->store(false);
}

void ConnectionGuard::response_sent() {
  if (!current_reading) return;
  current_since->store(Clock::now().time_since_epoch().count());
  current_bytes_before->store(tcp_bytes_received(current_socket));
  current_reading->store(true);
}

void ConnectionGuard::end_connection() {
  if (current_socket >= 0) ::shutdown(current_socket, SHUT_RDWR);  // httplib's next read ends
}

void ConnectionGuard::watch() {
  std::unique_lock lock(mutex_);
  while (!stopped_) {
    stopping_.wait_for(lock, std::chrono::milliseconds(10));
    const Clock::rep now = Clock::now().time_since_epoch().count();
    const Clock::rep deadline =
        std::chrono::duration_cast<Clock::duration>(request_deadline_).count();
    for (auto& [inode, connection] : open_) {
      if (!connection->reading.load() || connection->shut) continue;
      if (now - connection->since.load() > deadline ||
          tcp_bytes_received(connection->socket) - connection->bytes_before.load() >
              max_request_bytes_)
        connection->shut_down();
    }
  }
}

void ConnectionGuard::shutdown() {
  {
    std::lock_guard lock(mutex_);
    if (stopped_) return;
    stopped_ = true;
    // The server stops: end every connection's read now rather than at its read timeout.
    for (auto& [inode, connection] : open_) connection->shut_down();
  }
  stopping_.notify_all();
  watchdog_.join();
  pool_.shutdown();
}

}  // namespace bikeofc::dashboard
