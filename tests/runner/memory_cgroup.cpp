#include "memory_cgroup.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace bikeofc::testing {
namespace {

/// Writes `value` to a control file: the kernel's error ("" on success).
std::string write_control(const std::filesystem::path& file, const std::string& value) {
  const int descriptor = open(file.c_str(), O_WRONLY | O_CLOEXEC);
  if (descriptor < 0) return file.string() + ": " + std::strerror(errno);
  const ssize_t written = write(descriptor, value.data(), value.size());
  const int error = errno;
  close(descriptor);
  if (written != static_cast<ssize_t>(value.size()))
    return "writing '" + value + "' to " + file.string() + ": " + std::strerror(error);
  return "";
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The value of `key` in a flat keyed file ("oom_kill 3\n..."), or -1.
std::int64_t keyed_value(const std::string& text, const std::string& key) {
  std::istringstream lines(text);
  std::string name;
  std::int64_t value = 0;
  while (lines >> name >> value) {
    if (name == key) return value;
  }
  return -1;
}

struct Hierarchy {
  bool version2 = false;
  std::filesystem::path mount;  // of the hierarchy holding this process's memory controller
  std::string own;              // this process's cgroup in it ("/a/b")
};

/// Where this process's memory is accounted: the v1 memory controller if it is mounted,
/// else the unified (v2) hierarchy.
std::optional<Hierarchy> memory_hierarchy(std::string& why_not) {
  std::ifstream cgroups("/proc/self/cgroup");
  std::optional<std::string> unified;
  for (std::string line; std::getline(cgroups, line);) {
    const auto first = line.find(':');
    const auto second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    // ",memory," or ",cpu,cpuacct,": the list with a comma at each end, to find whole names.
    std::string controllers(1, ',');
    controllers.append(line, first + 1, second - first - 1).push_back(',');
    const std::string path = line.substr(second + 1);
    if (controllers.find(",memory,") != std::string::npos &&
        std::filesystem::exists("/sys/fs/cgroup/memory/memory.limit_in_bytes")) {
      return Hierarchy{false, "/sys/fs/cgroup/memory", path};
    }
    if (controllers == ",,") unified = path;
  }
  if (!unified) {
    why_not = "no memory controller in /proc/self/cgroup";
    return std::nullopt;
  }
  for (const char* mount : {"/sys/fs/cgroup", "/sys/fs/cgroup/unified"}) {
    if (read_text(std::filesystem::path(mount) / "cgroup.controllers").find("memory") !=
        std::string::npos)
      return Hierarchy{true, mount, *unified};
  }
  why_not = "the cgroup v2 hierarchy has no memory controller";
  return std::nullopt;
}

}  // namespace

MemoryCgroup::MemoryCgroup(std::int64_t limit_bytes) {
  const std::optional<Hierarchy> hierarchy = memory_hierarchy(why_not_);
  if (!hierarchy) return;
  version2_ = hierarchy->version2;
  std::filesystem::path parent =
      hierarchy->mount / std::filesystem::path(hierarchy->own).relative_path();
  if (version2_ && hierarchy->own != "/") {
    // v2 enables controllers only for the children of a cgroup without processes of its
    // own: the new cgroup goes beside this process's, not under it.
    parent = parent.parent_path();
  }
  if (version2_ &&
      read_text(parent / "cgroup.subtree_control").find("memory") == std::string::npos) {
    if (const std::string error = write_control(parent / "cgroup.subtree_control", "+memory");
        !error.empty()) {
      why_not_ = "cannot enable the memory controller: " + error;
      return;
    }
  }
  static int counter = 0;
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path path =
      parent / ("bikeofc-test-" + std::to_string(getpid()) + "-" + std::to_string(++counter) +
                (test != nullptr ? "-" + std::string(test->name()).substr(0, 40) : ""));
  std::error_code error;
  if (!std::filesystem::create_directory(path, error)) {
    why_not_ = "cannot create " + path.string() + ": " + error.message();
    return;
  }
  const std::string bytes = std::to_string(limit_bytes);
  std::string failed =
      write_control(path / (version2_ ? "memory.max" : "memory.limit_in_bytes"), bytes);
  if (failed.empty()) {
    // Swap off, as the units' MemoryMax= with MemorySwapMax= left alone on a host without
    // swap: optional files (absent without swap accounting).
    if (version2_) {
      if (std::filesystem::exists(path / "memory.swap.max"))
        failed = write_control(path / "memory.swap.max", "0");
    } else if (std::filesystem::exists(path / "memory.memsw.limit_in_bytes")) {
      failed = write_control(path / "memory.memsw.limit_in_bytes", bytes);
    }
  }
  if (!failed.empty()) {
    why_not_ = "cannot set the memory limit: " + failed;
    std::filesystem::remove(path, error);
    return;
  }
  path_ = path;
}

MemoryCgroup::~MemoryCgroup() {
  if (path_.empty()) return;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (;;) {
    std::istringstream pids(read("cgroup.procs"));
    bool any = false;
    for (pid_t pid = 0; pids >> pid;) {
      kill(pid, SIGKILL);
      any = true;
    }
    if (!any || std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  rmdir(path_.c_str());
}

std::string MemoryCgroup::read(const std::string& file) const { return read_text(path_ / file); }

std::vector<std::string> MemoryCgroup::wrap(const std::vector<std::string>& argv) const {
  std::vector<std::string> wrapped{"/bin/sh", "-c", "echo $$ > \"$0\" && exec \"$@\"",
                                   (path_ / "cgroup.procs").string()};
  wrapped.insert(wrapped.end(), argv.begin(), argv.end());
  return wrapped;
}

std::int64_t MemoryCgroup::oom_kills() const {
  return keyed_value(read(version2_ ? "memory.events" : "memory.oom_control"), "oom_kill");
}

std::optional<std::int64_t> MemoryCgroup::peak_bytes() const {
  const std::string text = read(version2_ ? "memory.peak" : "memory.max_usage_in_bytes");
  if (text.empty()) return std::nullopt;
  return std::stoll(text);
}

protocol::ChildProcess& start_coordinator_in(RunnerHarness& harness, const MemoryCgroup& cgroup,
                                             const std::string& database,
                                             const std::string& log_name,
                                             const std::vector<std::string>& extra) {
  std::vector<std::string> argv{BIKEOFC_TEST_COORDINATOR, "--db", database, "--domain",
                                std::to_string(harness.domain())};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return harness.start_child(cgroup.wrap(argv), log_name);
}

}  // namespace bikeofc::testing
