#pragma once
// What every multi-process runner test owns, and releases even when it fails: a DDS
// domain id no concurrent test run uses (a lock file per id), a temporary directory, and
// the child processes (protocol::ChildProcess kills and reaps by PID on destruction).

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <list>
#include <string>
#include <vector>

#include "bikeofc/protocol/child_process.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::testing {

/// "Suite.Name" of the running GoogleTest test.
std::string current_test_name();
/// The peak resident memory of a process [MB] (VmHWM of /proc/PID/status); -1 if unreadable.
double peak_rss_megabytes(pid_t pid);

/// A DDS domain id in 1..230 held for the lifetime of this object: the search starts at a
/// hash of the test name and the PID, and takes the first id whose lock file
/// (/tmp/bikeofc-test-domain-<id>.lock, flock) no other process holds.
class DomainLease {
 public:
  explicit DomainLease(const std::string& test_name);
  ~DomainLease();
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;
  int id() const { return id_; }

 private:
  int id_ = 0;
  int fd_ = -1;
};

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

/// One test's processes, domain and files. On destruction, kills the children still
/// running; if the test failed, prints every log first.
class RunnerHarness {
 public:
  RunnerHarness();
  ~RunnerHarness();

  int domain() const { return domain_.id(); }
  /// A second domain, for runs that must not meet this test's coordinator (references).
  int other_domain() const { return other_domain_.id(); }
  std::filesystem::path file(const std::string& name) const { return dir_.path() / name; }
  std::string write_file(const std::string& name, const std::string& text) const;
  /// Every child's environment: CYCLONEDDS_URI (the loopback config) plus `extra`.
  std::vector<std::string> environment(const std::vector<std::string>& extra = {}) const;

  protocol::ChildProcess& start_coordinator(const std::string& database,
                                            const std::string& log_name,
                                            const std::vector<std::string>& extra_env = {});
  protocol::ChildProcess& start_worker(int threads, const std::string& log_name,
                                       const std::vector<std::string>& extra_env = {});
  /// Runs `bikeofc args...` to completion (killed after `timeout`).
  CommandResult run_cli(const std::vector<std::string>& args,
                        const std::vector<std::string>& extra_env = {},
                        std::chrono::seconds timeout = std::chrono::seconds(120));
  /// Starts `bikeofc args...` without waiting.
  protocol::ChildProcess& start_cli(const std::vector<std::string>& args,
                                    const std::string& log_name,
                                    const std::vector<std::string>& extra_env = {});
  /// Starts any program (argv[0] a path) with the test's environment.
  protocol::ChildProcess& start_child(const std::vector<std::string>& argv,
                                      const std::string& log_name,
                                      const std::vector<std::string>& extra_env = {});
  std::string read_log(const std::string& log_name) const;

 private:
  std::string log_path(const std::string& log_name);
  DomainLease domain_;
  DomainLease other_domain_;
  TempDir dir_;
  std::list<protocol::ChildProcess> children_;
  std::vector<std::string> logs_;
};

/// Polls `condition` every `interval` until it holds (true) or `timeout` passes (false); a
/// longer interval where a look starts processes (a Slurm query).
bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout,
                std::chrono::milliseconds interval = std::chrono::milliseconds(50));

/// The experiment's row, read with a fresh connection (the coordinator writes meanwhile).
std::optional<storage::ExperimentRow> read_experiment(const std::string& database, std::int64_t id);

/// Every result column of every trial, in (point, trial) order, as exact values: the
/// worker name and the run time are left out (they legitimately differ between runs).
struct TrialRow {
  std::int64_t point, trial;
  std::uint64_t seed;
  core::TrialResult result;
  std::string core_version, build_flags;
  bool operator==(const TrialRow&) const = default;
};
std::vector<TrialRow> trial_rows(const std::string& database, std::int64_t experiment_id);

/// rowid, point, trial, stored_at of every stored trial (to show rows are never rewritten).
struct StoredRowIdentity {
  std::int64_t rowid, point, trial;
  std::string stored_at;
  bool operator==(const StoredRowIdentity&) const = default;
};
std::vector<StoredRowIdentity> stored_row_identities(const std::string& database,
                                                     std::int64_t experiment_id);

/// An SDP sweep over speed_fraction with `points` points of `trials` trials of 5 s.
std::string sweep_spec(const std::string& name, int trials, int points, int job_size, int seed = 1,
                       double noise = 0.015);
bool has_status(const std::string& database, std::int64_t id, const std::string& status);
/// The experiment's stored trials (0 before it exists).
std::int64_t stored_trials(const std::string& database, std::int64_t id);
/// `bikeofc run` of `spec` on a database of its own (on other_domain()), as the undisturbed
/// reference of a disturbed run: its rows.
std::vector<TrialRow> reference_rows(RunnerHarness& harness, const std::string& spec_path,
                                     const std::string& db_name, int workers = 2);

/// A storm of SIGKILLs on a sweep (experiment 1 of `database`, `total` results): starts a
/// coordinator and three one-thread workers (with `worker_env`), submits `spec`, then every
/// 250 ms kills one worker (chosen by a generator seeded with `seed`) and starts another, 20
/// times, and on every fourth the coordinator too, 5 times. Fails the test (fatally) if the
/// sweep is done before the storm is; returns when the storm is over, the sweep going on.
void storm_of_kills(RunnerHarness& harness, const std::string& spec, const std::string& database,
                    std::int64_t total, const std::vector<std::string>& worker_env, unsigned seed);

/// The sum of "executed N trials" over a log's worker "stopping" lines.
std::int64_t trials_executed_in_log(const std::string& log_text);

}  // namespace bikeofc::testing
