#pragma once
// The worker service: announces itself (WorkerStatus: its build and one slot per thread),
// runs the jobs the coordinator writes to its (worker_id, slot) instances in its own
// partition, and returns each job's trial results as one JobResult.
//
// A slot runs one job at a time; a job that arrives for a busy slot waits (latest wins).
// A job from a different coordinator than the one running (the coordinator restarted)
// pre-empts the running job, whose result nobody would accept. Errors in a job
// (a bad point, an exception from the core) are returned as a failed JobResult with the
// error text; the worker itself keeps running.

#include <atomic>
#include <cstdint>
#include <string>

#include "bikeofc/protocol/deployment.hpp"

namespace bikeofc::worker {

struct WorkerOptions {
  int threads = 1;                  // slots: jobs (and so trials) run at once
  protocol::Deployment deployment;  // protocol::resolve_deployment
  // Testing only (set from BIKEOFC_TESTING_* environment variables by worker_main):
  std::string core_version_override;  // announce this core version instead of the build's
  std::int64_t trial_sleep_us = 0;    // after each trial or analysis (slow sweeps)
  std::int64_t fail_point = -1;       // trials of this point throw (retry tests)
};

struct WorkerSummary {
  std::int64_t trials_executed = 0;  // trials run to completion, results sent or not
  std::int64_t jobs_done = 0;
  std::int64_t jobs_failed = 0;
  std::int64_t malformed_messages = 0;
};

/// Runs until `stop` becomes true (polled every 100 ms), then leaves the domain cleanly.
/// @throws protocol::DdsError if the domain cannot be joined.
WorkerSummary run_worker(const WorkerOptions& options, const std::atomic<bool>& stop);

}  // namespace bikeofc::worker
