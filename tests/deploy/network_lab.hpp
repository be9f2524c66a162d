#pragma once
// Three hosts on a private network made of Linux network namespaces (tests/deploy/netns-lab
// builds it; see there for the topology), owned by one test: created in the constructor,
// deleted in the destructor, so they go away when the test fails too. Labs left behind by
// a test process that was killed are reaped when the next one starts.

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

namespace bikeofc::testing {

/// Network namespaces cannot be created here (no root, a restricted container): the
/// multi-host tests skip with this message.
class NetworkLabUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One "host" of the lab.
struct LabHost {
  std::string name;  // coordinator, worker-a, worker-b
  std::string network_namespace;
  std::string address;    // its IPv4 address on the lab network
  std::string interface;  // its interface on the lab network
};

struct CapturedCommand {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

/// Runs `argv` (argv[0] an absolute path) to completion, killed after `timeout`.
CapturedCommand capture_command(const std::vector<std::string>& argv,
                                std::chrono::seconds timeout = std::chrono::seconds(30));

/// The absolute path of iproute2's `ip`.
std::string ip_command();

class NetworkLab {
 public:
  /// @throws NetworkLabUnavailable where namespaces cannot be created,
  ///         std::runtime_error if building the lab fails otherwise.
  explicit NetworkLab(const std::string& label);
  ~NetworkLab();
  NetworkLab(const NetworkLab&) = delete;
  NetworkLab& operator=(const NetworkLab&) = delete;

  const LabHost& coordinator_host() const { return hosts_.at(0); }
  const LabHost& worker_host_a() const { return hosts_.at(1); }
  const LabHost& worker_host_b() const { return hosts_.at(2); }

  /// The argv prefix that runs a command on `host` (ip netns exec <namespace>).
  std::vector<std::string> run_on(const LabHost& host) const;
  /// Sets a worker host's only link up or down (the cable pulled, or plugged back).
  void set_link(const LabHost& host, bool up) const;
  /// PIDs of every process running on `host` (ip netns pids).
  std::vector<int> processes_on(const LabHost& host) const;

 private:
  std::string prefix_;
  std::vector<LabHost> hosts_;
};

}  // namespace bikeofc::testing
