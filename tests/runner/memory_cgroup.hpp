#pragma once
// A memory cgroup of its own for a test's process, as the shipped units' MemoryMax= puts the
// coordinator in one: a limit on memory with swap off, the kernel's OOM kills counted, the
// peak charge read back. cgroup v2 (memory.max, memory.swap.max, memory.events, memory.peak)
// or the v1 memory controller (memory.limit_in_bytes, memory.memsw.limit_in_bytes,
// memory.oom_control, memory.max_usage_in_bytes), whichever holds this process's memory.
// Creating one needs root (or a delegated hierarchy); available() says why not otherwise.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runner_harness.hpp"

namespace bikeofc::testing {

class MemoryCgroup {
 public:
  /// A new cgroup limited to `limit_bytes`, named after the test and this process.
  explicit MemoryCgroup(std::int64_t limit_bytes);
  /// Kills (SIGKILL, by PID) whatever still runs in it, then removes it.
  ~MemoryCgroup();
  MemoryCgroup(const MemoryCgroup&) = delete;
  MemoryCgroup& operator=(const MemoryCgroup&) = delete;

  bool available() const { return !path_.empty(); }
  /// Why no cgroup could be made (empty when available()).
  const std::string& unavailable_reason() const { return why_not_; }
  const std::filesystem::path& path() const { return path_; }

  /// `argv` run inside the cgroup from its first instruction: a shell writes its PID into
  /// cgroup.procs and execs argv (the same PID, so ChildProcess kills the program itself).
  std::vector<std::string> wrap(const std::vector<std::string>& argv) const;

  /// Processes the kernel's OOM killer ended in this cgroup so far.
  std::int64_t oom_kills() const;
  /// The largest charge so far [bytes] (anonymous memory and the page cache), if the kernel
  /// reports it (v2 before Linux 5.19 does not).
  std::optional<std::int64_t> peak_bytes() const;

 private:
  std::string read(const std::string& file) const;
  bool version2_ = false;
  std::filesystem::path path_;
  std::string why_not_;
};

/// The test's coordinator (on the harness's domain, with `extra` options) inside `cgroup`
/// from its first instruction.
protocol::ChildProcess& start_coordinator_in(RunnerHarness& harness, const MemoryCgroup& cgroup,
                                             const std::string& database,
                                             const std::string& log_name,
                                             const std::vector<std::string>& extra = {});

}  // namespace bikeofc::testing
