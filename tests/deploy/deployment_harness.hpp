#pragma once
// One bikeofc deployment on a network lab, as a test owns it: a DDS domain id no
// concurrent test uses, a deployment name of its own, a temporary directory, and the
// processes it started, each through deploy/bin/bikeofc-launch with the shipped
// deploy/bikeofc.env (the test overrides only what is per-host or per-test: domain, name,
// interface, peers, paths), inside `ip netns exec` on one of the lab's hosts. On
// destruction the processes are killed by PID before the lab goes; if the test failed,
// every log is printed first.

#include <chrono>
#include <filesystem>
#include <list>
#include <memory>
#include <string>
#include <vector>

#include "bikeofc/protocol/child_process.hpp"
#include "network_lab.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {

class DeploymentHarness {
 public:
  /// @throws NetworkLabUnavailable (the caller skips), std::runtime_error.
  DeploymentHarness();
  ~DeploymentHarness();

  int domain() const { return domain_.id(); }
  const std::string& deployment() const { return deployment_; }
  const NetworkLab& lab() const { return *lab_; }
  std::filesystem::path file(const std::string& name) const { return dir_.path() / name; }
  std::string write_file(const std::string& name, const std::string& text) const;
  std::string database() const { return file("coordinator.db").string(); }

  /// The launcher's settings for a process on `host` (the environment overrides of
  /// deploy/bikeofc.env), then `extra` ("NAME=value", later wins).
  std::vector<std::string> settings(const LabHost& host,
                                    const std::vector<std::string>& extra = {}) const;

  /// Starts `bikeofc-launch deploy/bikeofc.env <launcher_arguments...>` on `host`.
  protocol::ChildProcess& launch(const LabHost& host,
                                 const std::vector<std::string>& launcher_arguments,
                                 const std::string& log_name,
                                 const std::vector<std::string>& extra = {});
  protocol::ChildProcess& start_coordinator(const std::vector<std::string>& extra = {});
  protocol::ChildProcess& start_worker(const LabHost& host, int threads,
                                       const std::string& log_name,
                                       const std::vector<std::string>& extra = {});
  /// Runs `bikeofc <arguments...>` through the launcher on `host` to completion.
  CommandResult run_cli(const LabHost& host, const std::vector<std::string>& arguments,
                        const std::vector<std::string>& extra = {},
                        std::chrono::seconds timeout = std::chrono::seconds(60));
  std::string read_log(const std::string& log_name) const;
  /// How often the coordinator logged `worker` as joined (again after a lost link).
  std::size_t times_joined(const protocol::ChildProcess& worker) const;
  /// Waits until every one of `workers` has joined the coordinator at least once.
  bool wait_until_joined(const std::vector<const protocol::ChildProcess*>& workers,
                         std::chrono::seconds timeout = std::chrono::seconds(20)) const;

  /// The same spec through `bikeofc run` on loopback DDS (deploy/cyclonedds-loopback.xml)
  /// in the test's own namespace, on a domain of its own: the undisturbed reference.
  std::vector<TrialRow> loopback_reference_rows(const std::string& spec_path,
                                                const std::string& db_name);

 private:
  DomainLease domain_;
  DomainLease reference_domain_;
  std::string deployment_;
  TempDir dir_;
  std::unique_ptr<NetworkLab> lab_;
  std::list<protocol::ChildProcess> children_;  // destroyed (killed) before lab_
  std::vector<std::string> logs_;
};

/// An SDP sweep of `points` x `trials` trials of 5 s, `job_size` trials per job.
std::string sdp_sweep_spec(const std::string& name, int trials, int points, int job_size);

/// The experiment id a `bikeofc submit` printed (0 if none).
std::int64_t submitted_id(const std::string& output);

bool experiment_has_status(const std::string& database, std::int64_t id, const std::string& status);
std::int64_t stored_trial_count(const std::string& database, std::int64_t id);

/// "<host>:<pid>", the worker column of the trials a worker process stored.
std::string worker_name(const protocol::ChildProcess& worker);

}  // namespace bikeofc::testing
