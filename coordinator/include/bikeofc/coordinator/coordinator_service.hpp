#pragma once
// The coordinator service: owns the result database, expands submitted specs into jobs,
// gives each job to exactly one worker slot at a time, stores the results, and answers
// submit / cancel / resume / status / workers requests.
//
// It is a DDS loop (src/coordinator_service.cpp: a handler per reader, over
// protocol/well_formed_samples.hpp, which drops malformed samples) composing
//   - WorkerRegistry (src/worker_registry.hpp): the workers known, their job writers, who
//     is lost, and what `workers` answers;
//   - RequestHandler (src/request_handler.hpp): submit, cancel, resume, status and workers
//     requests and their replies;
//   - RunningExperiments (src/running_experiments.hpp): each experiment from its start or
//     resumption to its end, its jobs planned, its results stored, its failure kept;
// and plain parts that are tested without DDS:
//   - ExperimentIntake (src/experiment_intake.hpp): parses and stores submissions on a
//     thread of its own, so that a million-point sweep never stalls the loop;
//   - JobCursor (job_plan.hpp): plans each experiment's jobs a few points at a time;
//   - JobScheduler (job_scheduler.hpp): placement, nonces, deadlines, retries, quarantine;
//   - result_checks.hpp: whether a result's numbers can be a trial of its point at all;
//   - ResultBuffer (result_buffer.hpp): batching into the store, and what a failed write
//     (a full disk) means: the experiment fails with the store's message, nothing stored
//     is lost, and `resume` continues it later.
//
// Assignment: workers announce slots (WorkerStatus); the coordinator writes a job to the
// (worker_id, slot) instance in that worker's partition and writes nothing more to that
// slot until the job's result came back, the worker is gone, or the job missed its
// deadline (then the slot stays blocked until the worker answers for it).
// A result is stored only when it comes from the assigned worker's DDS participant with
// the assignment's nonce, from the coordinator's core version, and with plausible numbers;
// anything else is counted and logged, never stored.
// Restart: experiments left queued or running are resumed at start, from their stored
// spec, skipping the trials already stored (an experiment of another core version is not
// resumed: its results would mix versions; the log and status say so; nor is one over the
// planning limits, or one whose resumption ended the coordinator max_resume_crashes times
// in a row: it is marked failed, saying why).
// Planning: an adaptive experiment's rounds are planned on a thread of their own
// (src/round_planner.hpp), reading only the trials stored since its last round.
// Workers: every WorkerStatus is judged by its DDS participant first (worker_roster.hpp).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

#include "bikeofc/coordinator/job_scheduler.hpp"
#include "bikeofc/coordinator/worker_roster.hpp"
#include "bikeofc/protocol/deployment.hpp"
#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::coordinator {

struct CoordinatorOptions {
  std::string database_path;
  protocol::Deployment deployment;  // protocol::resolve_deployment
  spec::SpecLimits limits;          // what one submission may ask for
  SchedulerOptions scheduling;      // attempts per job, deadlines, quarantine
  WorkerLimits workers;             // worker ids per DDS participant, slots per worker
  double flush_seconds = 0.05;      // results are stored at least this often...
  std::size_t flush_rows = 1000;    // ...and whenever this many are waiting
  double progress_log_seconds = 5.0;
  // Starts in a row whose resumption of an experiment ended the coordinator before it got
  // through, after which the experiment is marked failed instead (the crash-loop breaker).
  int max_resume_crashes = 3;
  std::string core_version_override;    // testing only: pretend this core version
  int testing_job_writer_failures = 0;  // testing only: fail this many job writer creations
  bool testing_crash_planning = false;  // testing only: die (SIGKILL) when planning a round
  // Testing only: the intake waits this long after each transaction of a large experiment's
  // points, so that a test of its fairness does not depend on how fast this machine stores.
  std::chrono::milliseconds testing_intake_pause{0};
};

/// Runs until `stop` becomes true (polled at least every 50 ms), then stores what it has
/// and leaves the domain. @throws std::exception if the database or DDS cannot be opened.
void run_coordinator(const CoordinatorOptions& options, const std::atomic<bool>& stop);

}  // namespace bikeofc::coordinator
