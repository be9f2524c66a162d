#pragma once
// The coordinator service: owns the result database, expands submitted specs into jobs,
// gives each job to exactly one worker slot at a time, stores the results, and answers
// submit / cancel / status requests.
//
// Assignment: workers announce slots (WorkerStatus); the coordinator writes a job to the
// (worker_id, slot) instance in that worker's partition and writes nothing more to that
// slot until the job's result came back or the worker is gone. A job is outstanding in at
// most one assignment; a result whose assignment is no longer outstanding is ignored.
//
// Failures:
//   - a worker whose participant lease ends (SIGKILL: about 1 s with the shipped config) or
//     that leaves: its outstanding jobs go back to the front of the queue;
//   - a job that fails on a worker is retried up to max_attempts times in all, on another
//     worker when one is available; then its trials are recorded as failed with the last
//     worker's error text. The rest of the experiment still runs; it ends "failed" (its
//     stored trials stay usable), otherwise "done";
//   - a worker with another core version is told so (WorkerNotice) and gets no work;
//   - a malformed message is logged and counted, never trusted.
// Restart: experiments left queued or running are resumed at start, from their stored
// spec, skipping the trials already stored.

#include <atomic>
#include <cstdint>
#include <string>

#include "bikeofc/protocol/deployment.hpp"

namespace bikeofc::coordinator {

struct CoordinatorOptions {
  std::string database_path;
  protocol::Deployment deployment;  // protocol::resolve_deployment
  std::int64_t max_trials_total = 10'000'000;  // per experiment (spec::SpecLimits)
  int max_attempts = 3;                        // per job, counting the first
  double flush_seconds = 0.05;                 // results are stored at least this often...
  std::size_t flush_rows = 1000;               // ...and whenever this many are waiting
  double progress_log_seconds = 5.0;
  std::string core_version_override;           // testing only: pretend this core version
};

/// Runs until `stop` becomes true (polled at least every 50 ms), then stores what it has
/// and leaves the domain. @throws std::exception if the database or DDS cannot be opened.
void run_coordinator(const CoordinatorOptions& options, const std::atomic<bool>& stop);

}  // namespace bikeofc::coordinator
