#pragma once
// Which job runs where, and what happens when it does not come back: the coordinator's
// scheduling as a plain class with no DDS in it (the service moves messages in and out).
//
// - Workers offer slots; place() puts queued jobs on free slots, each placement with a
//   fresh assignment id and a random nonce that only the assigned worker is told.
// - settle() accepts a result only from the worker the job was placed on: the same worker
//   id, the same DDS participant (the sender the service read off the sample) and the
//   placement's nonce. Anything else is refused, counted, and changes nothing.
// - Deadlines: a placement must finish, or show progress, within an allowance of
//   clamp(safety_factor x expected seconds of its remaining results, floor, cap) (a trial
//   job's trials, or an analysis), the expectation coming from the seconds per result
//   measured at the job's point (else its
//   experiment, else the planner's estimate). Progress reports extend it. A placement past
//   its deadline is retired: its job goes back to the front of the queue, its slot stays
//   blocked until the worker answers for it or leaves (a hung thread cannot run more), and
//   its late result is refused. A worker that misses quarantine_after deadlines in a row
//   is quarantined: it gets no more jobs and its other jobs are re-queued.
// - A job that fails on a worker is retried up to max_attempts in all, preferring workers
//   it has not failed on; then it is given up (the caller records it as failed).
// - A worker that leaves (lease expired, clean stop) gives its jobs back to the queue.
// - Fair share between experiments: a free slot gets a job of the experiment with the fewest
//   jobs running now (ties: the oldest), first come first placed within an experiment, so
//   that a huge sweep submitted first does not hold back a small experiment submitted after
//   it; each runs on about an equal share of the slots while both have jobs queued.

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "bikeofc/coordinator/job_plan.hpp"
#include "bikeofc/protocol/messages.hpp"

namespace bikeofc::coordinator {

using SchedulerClock = std::chrono::steady_clock;

struct DeadlinePolicy {
  double safety_factor = 4.0;   // allowance = factor x expected seconds of the remaining results,
  double floor_seconds = 10.0;  // at least this (progress is reported about every second),
  double cap_seconds = 900.0;   // at most this
  int quarantine_after = 2;     // missed deadlines in a row before a worker gets no more jobs
};

struct SchedulerOptions {
  int max_attempts = 3;  // per job, counting the first
  DeadlinePolicy deadlines;
};

/// A job put on a worker slot: what the service writes to that slot.
struct Placement {
  std::string worker_id;
  std::int32_t slot = 0;
  std::uint64_t assignment_id = 0;
  std::uint64_t nonce = 0;
  Job job;
};

/// What a result claims about itself, to be checked against its placement.
struct ResultClaim {
  std::uint64_t assignment_id = 0;
  std::uint64_t nonce = 0;
  std::string worker_id;
  std::uint64_t sender = 0;  // the DDS participant that wrote the result
  Job job;                   // experiment, point and work (trials or analysis) it says it holds
};

enum class Verdict {
  accepted,        // from the assigned worker, for its current placement
  unknown,         // no such placement outstanding: stale, retired, cancelled or invented
  wrong_worker,    // another worker id, or another DDS participant, than the assigned one
  wrong_nonce,     // the assigned worker id but not the placement's nonce
  mismatched_job,  // the placement's credentials but another job's work
};
const char* to_string(Verdict verdict);

/// A job with its attempts so far (the workers it failed on are avoided next time).
struct ScheduledJob {
  Job job;
  int attempts = 0;  // failed or expired attempts so far
  std::set<std::string> failed_on;
  std::string last_error;
};

/// A job that failed on every attempt: the caller records its work as failed.
struct GivenUp {
  Job job;
  int attempts = 0;
  std::string error;
};

/// A placement retired at its deadline (for the log and for status). A deadline missed
/// counts as a failed attempt of the job: a job that hangs every worker is given up.
struct Expiry {
  Placement placement;
  double waited_seconds = 0.0;  // since the placement or its last progress
  bool quarantined = false;     // this miss quarantined its worker
  std::optional<GivenUp> given_up;
};

/// A placement as `status` and `workers` show it.
struct PlacementView {
  Placement placement;
  std::int32_t trials_done = 0;  // as last reported by the worker
  double running_seconds = 0.0;
  double seconds_to_deadline = 0.0;  // negative: overdue
};

enum class WorkerState { active, quarantined };
const char* to_string(WorkerState state);

struct WorkerView {
  std::string worker_id;
  std::string name;
  std::int32_t slots = 0;
  std::int32_t blocked_slots = 0;  // held by retired placements (hung threads)
  std::int64_t jobs_done = 0;
  // Results of its jobs that passed the checks, counted as they arrive (count_results).
  std::int64_t trials = 0;
  std::int64_t analyses = 0;
  std::int64_t deadlines_missed = 0;
  WorkerState state = WorkerState::active;
  std::vector<PlacementView> current;
};

class JobScheduler {
 public:
  /// `nonce_seed`: seeds the nonce generator (the service uses std::random_device).
  JobScheduler(const SchedulerOptions& options, std::uint64_t nonce_seed);

  // ---- workers ----
  /// A new worker (an id seen before keeps its state; its slot count may grow).
  void add_worker(const std::string& worker_id, const std::string& name, std::int32_t slots,
                  std::uint64_t sender);
  bool has_worker(const std::string& worker_id) const;
  /// Forgets a worker; its outstanding jobs go back to the front of the queue. Returns
  /// how many jobs went back.
  std::size_t remove_worker(const std::string& worker_id);
  /// Progress reported by a worker: a placement whose trial count grew gets more time.
  void report_progress(const std::string& worker_id,
                       const std::vector<protocol::SlotProgress>& progress,
                       SchedulerClock::time_point now);

  // ---- jobs ----
  /// Queues jobs at the back (first come, first placed within their experiment; between
  /// experiments the fair share above), with the planner's estimate of
  /// one result's seconds (a trial's, or an analysis's) for their experiment, used until
  /// result times are measured.
  void enqueue(const std::vector<Job>& jobs, double estimated_result_seconds);
  /// Drops the experiment's queued jobs and forgets its placements (their results will be
  /// refused as unknown; the slots free up when those results arrive).
  void drop_experiment(std::int64_t experiment_id);
  std::size_t queued() const { return queue_.size(); }
  std::int64_t queued_jobs(std::int64_t experiment_id) const;
  std::int64_t outstanding_jobs(std::int64_t experiment_id) const;

  /// Places queued jobs on the free slots of active workers for which `can_send(worker_id)`
  /// holds (the service checks that the worker's job reader is matched).
  std::vector<Placement> place(SchedulerClock::time_point now,
                               const std::function<bool(const std::string&)>& can_send);
  /// A placement that could not be written: its job goes back to the front, its slot frees.
  void unplace(const Placement& placement);

  /// Checks a result against its placement; when accepted the placement ends (its slot is
  /// free again) and `settled` is set. Nothing else changes, except that a result from the
  /// right worker for one of its retired placements frees that slot (and is refused).
  Verdict settle(const ResultClaim& claim, ScheduledJob& settled);
  /// A settled job that failed on `worker_id`: queued again (to the front) while attempts
  /// remain, otherwise returned as given up.
  std::optional<GivenUp> job_failed(ScheduledJob settled, const std::string& worker_id,
                                    const std::string& error);
  /// Counts the results of a settled job that passed the checks and go to the store, for
  /// `workers`: its trials, or its analysis.
  void count_results(const std::string& worker_id, std::int64_t trials, std::int64_t analyses);
  /// Measured seconds per result (trial, or analysis) of a point, from accepted results, for
  /// later deadlines.
  void record_result_seconds(std::int64_t experiment_id, std::int64_t point,
                             double seconds_per_result);

  /// Retires every placement past its deadline (see the top of this file).
  std::vector<Expiry> expire(SchedulerClock::time_point now);

  std::vector<WorkerView> workers(SchedulerClock::time_point now) const;
  /// Slots held by retired placements (their workers never answered for them).
  std::int64_t blocked_slots() const;
  std::size_t active_workers() const;
  std::size_t quarantined_workers() const;

 private:
  using QueuedJob = ScheduledJob;
  struct Outstanding {
    QueuedJob queued;
    Placement placement;
    SchedulerClock::time_point placed;
    SchedulerClock::time_point deadline;
    std::int32_t trials_done = 0;
  };
  struct WorkerRecord {
    std::string name;
    std::uint64_t sender = 0;
    std::vector<std::optional<std::uint64_t>> slots;  // the placement running in each slot
    std::set<std::uint64_t> retired;                  // retired placements still holding a slot
    std::int64_t jobs_done = 0;
    std::int64_t trials = 0;
    std::int64_t analyses = 0;
    std::int64_t deadlines_missed = 0;
    int missed_in_a_row = 0;
    WorkerState state = WorkerState::active;
  };

  double seconds_per_result(const Job& job) const;
  double allowance_seconds(const Job& job, std::int32_t results_left) const;
  bool may_run(const QueuedJob& queued, const std::string& worker_id) const;
  std::deque<QueuedJob>::iterator choose_job(const std::string& worker_id);
  void requeue_front(QueuedJob queued);
  /// Erases a placement from outstanding_, counting it off its experiment.
  std::map<std::uint64_t, Outstanding>::iterator end_placement(
      std::map<std::uint64_t, Outstanding>::iterator placed);
  void release_slot(WorkerRecord& worker, std::int32_t slot, std::uint64_t assignment_id);

  SchedulerOptions options_;
  std::mt19937_64 nonces_;
  std::uint64_t last_assignment_id_ = 0;
  std::deque<QueuedJob> queue_;
  std::map<std::uint64_t, Outstanding> outstanding_;
  // By experiment, kept with queue_ and outstanding_ (no zero entries): the fair share's
  // counts, and queued_jobs() and outstanding_jobs() without a scan.
  std::map<std::int64_t, std::int64_t> queued_count_;
  std::map<std::int64_t, std::int64_t> running_count_;
  std::map<std::string, WorkerRecord> workers_;
  std::map<std::int64_t, double> estimated_seconds_;  // by experiment: the planner's guess
  std::map<std::int64_t, double> measured_seconds_;   // by experiment: running mean
  std::map<std::pair<std::int64_t, std::int64_t>, double> point_seconds_;  // bounded, see .cpp
};

}  // namespace bikeofc::coordinator
