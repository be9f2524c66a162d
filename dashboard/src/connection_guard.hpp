#pragma once
// The dashboard's connections, bounded: cpp-httplib (0.11) serves each connection on a thread
// of its pool and bounds each read by its read timeout, but not a request as a whole, so a
// client that sends one header byte every few seconds holds its thread for ever, and with as
// many such clients as threads the dashboard is unreachable. This task queue (the pool that
// httplib::Server::new_task_queue asks for) runs the connections on threads of its own, more
// than the connection limit, and
//   - closes a connection at once when max_connections are open already;
//   - shuts down a connection whose request (its head and body, from the connection's start
//     or the previous response) is not in after request_deadline, or has brought more than
//     max_request_bytes (the kernel's count of bytes received, TCP_INFO, checked every 10 ms:
//     httplib 0.11 reads a header line of any length into memory), which ends its read.
// httplib hands over a connection as a closure; its socket is found as the one socket on the
// server's port that is connected and not yet known (ConnectionGuard::enqueue runs on the
// accepting thread, right after the accept). The route handlers call request_read() when a
// request is in, httplib's logger (called once a response is written) response_sent() (the
// next request's clock starts) or end_connection().

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

namespace bikeofc::dashboard {

class ConnectionGuard : public httplib::TaskQueue {
 public:
  /// Guards the connections of the server listening on `port`.
  ConnectionGuard(int port, std::size_t max_connections, std::chrono::milliseconds request_deadline,
                  std::uint64_t max_request_bytes);
  ~ConnectionGuard() override;

  void enqueue(std::function<void()> connection) override;
  void shutdown() override;

  /// On the connection's own thread: its request is in (its handler runs).
  static void request_read();
  /// On the connection's own thread: a response went out; the next request's clock starts.
  static void response_sent();
  /// On the connection's own thread, once a response is out: ends the connection (a refused
  /// request's body is never read; httplib would read it as the next request).
  static void end_connection();

 private:
  struct Connection;
  std::shared_ptr<Connection> adopt_new_socket();
  void watch();

  const int port_;
  const std::size_t max_connections_;
  const std::chrono::milliseconds request_deadline_;
  const std::uint64_t max_request_bytes_;
  httplib::ThreadPool pool_;
  mutable std::mutex mutex_;
  std::condition_variable stopping_;
  bool stopped_ = false;
  std::map<unsigned long, std::shared_ptr<Connection>> open_;  // by socket inode
  std::thread watchdog_;
};

}  // namespace bikeofc::dashboard
