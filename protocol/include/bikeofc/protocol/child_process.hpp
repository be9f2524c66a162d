#pragma once
// A local child process owned by its parent: `bikeofc run` starts the coordinator and the
// workers with it, the runner tests start every real binary with it. The destructor kills
// (SIGKILL, by PID) and reaps a child still running, so no process outlives its owner's
// scope, on success, on failure and on exceptions alike. A child runs in a process group of
// its own: a terminal's Ctrl-C reaches its owner only, which stops it.

#include <sys/types.h>

#include <chrono>
#include <csignal>
#include <optional>
#include <string>
#include <vector>

namespace bikeofc::protocol {

class ChildProcess {
 public:
  /// Starts `argv[0]` (a path) with `argv`, the environment plus `extra_environment`
  /// ("NAME=value"), stdout and stderr appended to `log_path` (inherited when empty).
  /// The child gets `parent_death_signal` if this process dies first (even by SIGKILL).
  /// An `argv[0]` that cannot be executed shows as exit code 127.
  /// @throws std::runtime_error if it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path,
               const std::vector<std::string>& extra_environment = {},
               int parent_death_signal = SIGKILL);
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// False once it has exited (and been reaped).
  bool running();
  void send_signal(int signal_number) const;
  /// Waits up to `timeout` for it to exit; its exit code (128 + signal if killed by one),
  /// or nothing if it still runs.
  std::optional<int> wait_for(std::chrono::milliseconds timeout);
  /// SIGTERM, then SIGKILL after `grace`; returns the exit code.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(10000));
  /// SIGKILL and reap.
  int kill_now();

 private:
  bool reap(bool block);
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

}  // namespace bikeofc::protocol
