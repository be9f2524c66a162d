#include "network_lab.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bikeofc/protocol/child_process.hpp"

namespace bikeofc::testing {

namespace fs = std::filesystem;

CapturedCommand capture_command(const std::vector<std::string>& argv,
                                std::chrono::seconds timeout) {
  static std::atomic<int> counter{0};
  const fs::path log = fs::temp_directory_path() / ("bikeofc-capture-" + std::to_string(getpid()) +
                                                    "-" + std::to_string(++counter) + ".log");
  CapturedCommand result;
  {
    protocol::ChildProcess child(argv, log.string());
    const auto code = child.wait_for(timeout);
    result.exit_code = code ? *code : child.kill_now();
  }
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  result.output = text.str();
  std::error_code ignored;
  fs::remove(log, ignored);
  return result;
}

std::string ip_command() {
  for (const char* candidate : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (::access(candidate, X_OK) == 0) return candidate;
  }
  throw NetworkLabUnavailable("iproute2's ip is not installed (scripts/setup installs it)");
}

namespace {

constexpr int lab_cannot_be_created = 3;  // netns-lab's exit code

std::vector<std::string> lab_command(const std::vector<std::string>& arguments) {
  std::vector<std::string> argv{BIKEOFC_TEST_NETNS_LAB};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return argv;
}

}  // namespace

NetworkLab::NetworkLab(const std::string& label) {
  if (::geteuid() != 0)
    throw NetworkLabUnavailable("network namespaces need root; this runs as uid " +
                                std::to_string(::geteuid()));
  ip_command();
  capture_command(lab_command({"reap"}));
  prefix_ = "bikeofc-lab-" + std::to_string(getpid()) + "-" + label;
  const CapturedCommand up = capture_command(lab_command({"up", prefix_}));
  if (up.exit_code == lab_cannot_be_created) throw NetworkLabUnavailable(up.output);
  if (up.exit_code != 0) {
    capture_command(lab_command({"down", prefix_}));
    throw std::runtime_error("netns-lab up " + prefix_ + " failed (" +
                             std::to_string(up.exit_code) + "): " + up.output);
  }
  std::istringstream lines(up.output);
  LabHost host;
  while (lines >> host.name >> host.network_namespace >> host.address >> host.interface)
    hosts_.push_back(host);
  if (hosts_.size() != 3) {
    capture_command(lab_command({"down", prefix_}));
    throw std::runtime_error("netns-lab up printed an unexpected host list: " + up.output);
  }
}

NetworkLab::~NetworkLab() { capture_command(lab_command({"down", prefix_})); }

std::vector<std::string> NetworkLab::run_on(const LabHost& host) const {
  return {ip_command(), "netns", "exec", host.network_namespace};
}

void NetworkLab::set_link(const LabHost& host, bool up) const {
  const std::string which = host.name == "worker-a" ? "a" : host.name == "worker-b" ? "b" : "";
  if (which.empty()) throw std::invalid_argument("set_link: only worker hosts have a single link");
  const CapturedCommand result =
      capture_command(lab_command({"link", prefix_, which, up ? "up" : "down"}));
  if (result.exit_code != 0) throw std::runtime_error("netns-lab link failed: " + result.output);
}

std::vector<int> NetworkLab::processes_on(const LabHost& host) const {
  const CapturedCommand result =
      capture_command({ip_command(), "netns", "pids", host.network_namespace});
  std::istringstream pids(result.output);
  std::vector<int> found;
  for (int pid; pids >> pid;) found.push_back(pid);
  return found;
}

}  // namespace bikeofc::testing
