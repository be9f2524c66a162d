#include "bikeofc/coordinator/coordinator_service.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "bikeofc/coordinator/adaptive_rounds.hpp"
#include "bikeofc/coordinator/job_plan.hpp"
#include "bikeofc/coordinator/result_buffer.hpp"
#include "bikeofc/coordinator/result_checks.hpp"
#include "bikeofc/core/build_info.hpp"
#include "bikeofc/protocol/endpoints.hpp"
#include "bikeofc/protocol/process_identity.hpp"
#include "bikeofc/protocol/well_formed_samples.hpp"
#include "bikeofc/storage/database_lock.hpp"
#include "bikeofc/storage/database_waits.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "bikeofc/storage/storage_unavailable.hpp"
#include "coordinator_log.hpp"
#include "refusal_log.hpp"
#include "request_handler.hpp"
#include "running_experiments.hpp"
#include "seconds_since.hpp"
#include "worker_registry.hpp"

namespace bikeofc::coordinator {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;
using protocol::JobAssignment;
using protocol::JobResult;
using protocol::Request;
using protocol::WorkerStatus;
using storage::ExperimentStatus;

/// The store as the result buffer sees it.
class StoreSink final : public ResultSink {
 public:
  explicit StoreSink(storage::ResultStore& store) : store_(store) {}
  std::int64_t store_trials(std::span<const storage::StoredTrial> rows) override {
    return store_.insert_trials(rows);
  }
  std::int64_t store_stability(std::span<const storage::StoredStability> rows) override {
    return store_.insert_stability(rows);
  }
  std::int64_t store_blocks(std::span<const storage::StoredTrialBlock> rows) override {
    return store_.insert_trial_blocks(rows);
  }

 private:
  storage::ResultStore& store_;
};

class Coordinator {
 public:
  explicit Coordinator(const CoordinatorOptions& options, const std::atomic<bool>& stop)
      : options_(options),
        stop_(stop),
        database_lock_(options.database_path),
        coordinator_id_("coordinator-" + protocol::host_name() + "-" + std::to_string(getpid()) +
                        "-" + protocol::random_hex(8)),
        core_version_(options.core_version_override.empty() ? core::core_version()
                                                            : options.core_version_override),
        store_(options.database_path),
        sink_(store_),
        buffer_(sink_, options.flush_seconds, options.flush_rows),
        scheduler_(options.scheduling,
                   std::random_device{}() ^ (std::uint64_t{std::random_device{}()} << 32)),
        experiments_(options_, core_version_, store_, buffer_, scheduler_),
        participant_(options.deployment),
        status_reader_(participant_),
        result_reader_(participant_),
        request_reader_(participant_),
        workers_(participant_, scheduler_, refusals_, options.workers, coordinator_id_,
                 core_version_, options.testing_job_writer_failures),
        requests_(participant_, options_, coordinator_id_, core_version_, store_, scheduler_,
                  workers_, refusals_, experiments_),
        waitset_(participant_) {
    waitset_.attach_reader(status_reader_.handle());
    waitset_.attach_reader(result_reader_.handle());
    waitset_.attach_reader(request_reader_.handle());
    storage::set_database_wait_observer([](const std::string& text) { log(text); });
    storage::set_database_wait_hook([this] { serve_while_waiting(); });
  }
  ~Coordinator() {
    storage::set_database_wait_hook({});
    storage::set_database_wait_observer({});
  }

  void run() {
    log(coordinator_id_ + " starting: database " + options_.database_path + ", " +
        options_.deployment.describe() + ", core " + core_version_ + " [" + core::build_flags() +
        "]");
    experiments_.resume_unfinished();
    auto last_progress_log = Clock::now();
    while (!stop_.load()) {
      try {
        waitset_.wait(DDS_MSECS(20));
        const auto now = Clock::now();
        take_worker_statuses(now);
        take_results();
        take_requests();
        requests_.take_accepted();
        experiments_.take_planned();
        expire_deadlines(now);
        experiments_.refill_queue(workers_.accepted_slots());
        assign_jobs(now);
        if (buffer_.due(now)) experiments_.flush();
        experiments_.finish();
        experiments_.record_progress();
        if (seconds_since(last_progress_log) >= options_.progress_log_seconds) {
          experiments_.log_progress();
          experiments_.persist_failures();
          last_progress_log = Clock::now();
        }
      } catch (const std::exception& error) {
        // The service outlives any one bad message or failed call: log, pause, go on.
        log(std::string("error (continuing): ") + error.what());
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    experiments_.flush();
    experiments_.finish();
    experiments_.stopped_cleanly();  // a clean stop is no crash
    log("stopping: " + std::to_string(malformed_.count()) + " malformed and " +
        std::to_string(refusals_.total()) + " refused messages dropped, " + std::to_string(stale_) +
        " stale results ignored; unfinished experiments resume at the next start");
  }

 private:
  // ---- workers ----------------------------------------------------------------------

  /// Every status goes to the registry, which judges it by its sender first; a worker is
  /// gone when its participant has no status writer left (it left, or its lease expired).
  void take_worker_statuses(Clock::time_point now) {
    bool instance_ended = false;
    protocol::take_well_formed(status_reader_, "worker status", malformed_,
                               [&](const auto& received) {
                                 if (!received.alive) instance_ended = true;
                                 if (received.message)
                                   workers_.on_status(*received.message, received.sender, now);
                               });
    if (workers_.liveness_check_due(instance_ended, now))
      workers_.remove_departed(status_reader_.matched_participants());
  }

  // ---- assignment and deadlines -------------------------------------------------------

  void assign_jobs(Clock::time_point now) {
    if (scheduler_.queued() == 0) return;
    const auto can_send = [this](const std::string& worker_id) {
      return workers_.can_send(worker_id);
    };
    for (const Placement& placement : scheduler_.place(now, can_send)) {
      Experiment* experiment = experiments_.find(placement.job.experiment_id);
      const WorkerLink& link = workers_.at(placement.worker_id);
      JobAssignment message;
      message.worker_id = placement.worker_id;
      message.slot = placement.slot;
      message.coordinator_id = coordinator_id_;
      message.assignment_id = placement.assignment_id;
      message.nonce = placement.nonce;
      message.experiment_id = placement.job.experiment_id;
      message.point = placement.job.point;
      message.seed = experiment->spec.seed;
      message.work = placement.job.work;
      message.point_json = experiment->point_json(placement.job.point);
      try {
        link.job_writer->write(message);
      } catch (const std::exception& error) {
        log("cannot send a job to " + link.status.worker_name + ": " + error.what());
        scheduler_.unplace(placement);
        continue;
      }
      experiments_.mark_started(*experiment);
    }
  }

  void expire_deadlines(Clock::time_point now) {
    for (const Expiry& expiry : scheduler_.expire(now)) {
      const Job& job = expiry.placement.job;
      const std::string worker = workers_.name_of(expiry.placement.worker_id);
      log("job past its deadline on " + worker + " after " +
          std::to_string(expiry.waited_seconds).substr(0, 5) + " s without a result, experiment " +
          std::to_string(job.experiment_id) + " point " + std::to_string(job.point) + " " +
          protocol::to_string(job.work) + (expiry.given_up ? "; given up" : "; re-queued") +
          (expiry.quarantined ? "; worker " + worker + " quarantined (missed deadlines in a row)"
                              : ""));
      if (expiry.given_up) experiments_.give_up(*expiry.given_up);
    }
  }

  // ---- results ----------------------------------------------------------------------

  // A few results at a time, their rows stored once eight flushes' worth wait: a thousand
  // slots' results arrive together (a million trial rows at jobs of 1024), and taking them
  // all before storing any kept them all in memory at once (700 MiB), out of the caches
  // (bench/fleet_bench, README "What bounds a coordinator"). Fewer are stored after the
  // turn's assignments, as before (a flush before them delays every slot's next job). At
  // most 256 results a turn of the loop, so that results arriving as fast as they are
  // stored do not hold up the assignments (the rest are taken in the next turn, which does
  // not wait).
  void take_results() {
    constexpr std::size_t results_per_take = 16;
    constexpr int takes_per_turn = 16;
    for (int take = 0; take < takes_per_turn; ++take) {
      const std::size_t taken = protocol::take_well_formed(
          result_reader_, "job result", malformed_,
          [this](const auto& received) {
            if (received.message) handle_result(*received.message, received.sender);
          },
          results_per_take);
      if (buffer_.waiting() >= 8 * options_.flush_rows) experiments_.flush();
      if (taken < results_per_take) break;
    }
  }

  void handle_result(const JobResult& result, std::uint64_t sender) {
    if (result.coordinator_id != coordinator_id_)
      return;  // for an earlier coordinator: stale, not suspect
    ResultClaim claim;
    claim.assignment_id = result.assignment_id;
    claim.nonce = result.nonce;
    claim.worker_id = result.worker_id;
    claim.sender = sender;
    claim.job = {result.experiment_id, result.point, result.work};
    ScheduledJob settled;
    const Verdict verdict = scheduler_.settle(claim, settled);
    if (verdict != Verdict::accepted) {
      if (verdict != Verdict::unknown) {
        refusals_.refused(to_string(verdict), "a result for assignment " +
                                                  std::to_string(result.assignment_id) +
                                                  " claiming worker " + result.worker_name);
      } else {
        ++stale_;  // retired, cancelled, or re-placed after its worker was lost
      }
      return;
    }
    const Job job = settled.job;  // a copy: settled moves on when the job failed
    Experiment* experiment = experiments_.find(job.experiment_id);
    if (!experiment || experiment->failure) return;
    if (const std::string error = result_error(result, job, *experiment); !error.empty()) {
      const int attempt = settled.attempts + 1;
      if (auto given_up = scheduler_.job_failed(std::move(settled), result.worker_id, error)) {
        experiments_.give_up(*given_up);
      } else {
        log("job failed on " + result.worker_name + " (attempt " + std::to_string(attempt) +
            " of " + std::to_string(options_.scheduling.max_attempts) + "), experiment " +
            std::to_string(job.experiment_id) + " point " + std::to_string(job.point) + " " +
            protocol::to_string(job.work) + ": " + error + "; retrying");
      }
      return;
    }
    store_result(result, job, *experiment);
  }

  /// Why the result of `job`, settled, is not to be stored: the worker's error, another
  /// core version, another kind of job, or numbers no trial of its point can have (refused
  /// as implausible); empty if it is to be stored.
  std::string result_error(const JobResult& result, const Job& job, Experiment& experiment) {
    std::string error = result.ok ? "" : result.error;
    if (result.ok && result.core_version != core_version_) {
      error =
          "result computed by core " + result.core_version + ", coordinator has " + core_version_;
    }
    // settle() matched the result's work to the job's, so this is the job's kind.
    const protocol::JobKind expected = protocol::kind_of(job.work);
    if (error.empty() && protocol::kind_of(result.outcome) != expected) {
      error = expected == protocol::JobKind::stability ? "trial results for a stability job"
                                                       : "a stability result for a trial job";
    }
    if (error.empty()) {
      const core::PointSpec& point = experiment.point_spec(job.point);
      if (const auto* analysis = std::get_if<protocol::StabilityOutcome>(&result.outcome)) {
        if (auto why = implausible_stability(*analysis, point))
          error = "implausible stability result: " + *why;
      } else if (const auto* blocks =
                     std::get_if<std::vector<core::TrialBlockSummary>>(&result.outcome)) {
        for (const core::TrialBlockSummary& block : *blocks) {
          if (auto why = implausible_block(block, point)) {
            error = "implausible summary of trials " + std::to_string(block.first_trial) + "+" +
                    std::to_string(block.trials) + ": " + *why;
            break;
          }
        }
      } else {
        for (const auto& outcome : std::get<std::vector<protocol::TrialOutcome>>(result.outcome)) {
          if (auto why = implausible_trial(outcome, point)) {
            error = "implausible result of trial " + std::to_string(outcome.trial) + ": " + *why;
            break;
          }
        }
      }
      if (!error.empty()) {
        refusals_.refused("implausible values", error + " from " + result.worker_name);
      }
    }
    return error;
  }

  /// Hands the rows of an accepted result to the buffer and its times to the scheduler.
  void store_result(const JobResult& result, const Job& job, const Experiment& experiment) {
    const auto now = Clock::now();
    if (const auto* analysis = std::get_if<protocol::StabilityOutcome>(&result.outcome)) {
      std::vector<storage::StoredStability> rows;
      rows.push_back({job.experiment_id, job.point, analysis->stability, result.worker_name,
                      analysis->run_seconds, result.core_version, result.build_flags});
      scheduler_.record_result_seconds(job.experiment_id, job.point, analysis->run_seconds);
      scheduler_.count_results(result.worker_id, 0, 1);
      buffer_.add_stability(job.experiment_id, std::move(rows), now);
      return;
    }
    if (const auto* blocks = std::get_if<std::vector<core::TrialBlockSummary>>(&result.outcome)) {
      store_blocks(job, *blocks, result, now);
      return;
    }
    const auto& trials = std::get<std::vector<protocol::TrialOutcome>>(result.outcome);
    double seconds = 0.0;
    // Rows of earlier flushes written over: every field is set here.
    const std::span<storage::StoredTrial> rows =
        buffer_.add_trial_slots(job.experiment_id, trials.size(), now);
    for (std::size_t i = 0; i < trials.size(); ++i) {
      const protocol::TrialOutcome& outcome = trials[i];
      storage::StoredTrial& row = rows[i];
      row.experiment_id = job.experiment_id;
      row.point = job.point;
      row.trial = outcome.trial;
      row.seed = experiment.spec.seed;
      row.result = outcome.result;
      row.worker = result.worker_name;
      row.run_seconds = outcome.run_seconds;
      row.core_version = result.core_version;
      row.build_flags = result.build_flags;
      seconds += outcome.run_seconds;
    }
    if (!rows.empty()) {
      scheduler_.record_result_seconds(job.experiment_id, job.point,
                                       seconds / static_cast<double>(rows.size()));
    }
    scheduler_.count_results(result.worker_id, static_cast<std::int64_t>(rows.size()), 0);
  }

  void store_blocks(const Job& job, const std::vector<core::TrialBlockSummary>& blocks,
                    const JobResult& result, Clock::time_point now) {
    std::int64_t trials = 0;
    double seconds = 0.0;
    std::vector<storage::StoredTrialBlock> rows;
    rows.reserve(blocks.size());
    for (const core::TrialBlockSummary& block : blocks) {
      rows.push_back({job.experiment_id, job.point, block, result.worker_name, result.core_version,
                      result.build_flags});
      trials += block.trials;
      seconds += block.run_seconds;
    }
    if (trials > 0) {
      scheduler_.record_result_seconds(job.experiment_id, job.point,
                                       seconds / static_cast<double>(trials));
    }
    scheduler_.count_results(result.worker_id, trials, 0);
    buffer_.add_blocks(job.experiment_id, std::move(rows), now);
  }

  // ---- requests ---------------------------------------------------------------------

  /// While the main loop waits for another process's database lock (the wait hook,
  /// database_waits.hpp, between the back-off's tries, on this thread): status and workers
  /// are answered (RequestHandler::answer_while_waiting); every other request waits for the
  /// loop, in order (take_requests).
  void serve_while_waiting() {
    for (auto& received : request_reader_.take()) {
      if (!received.message || !requests_.answer_while_waiting(*received.message))
        deferred_requests_.push_back(std::move(received));
    }
  }

  void take_requests() {
    // Those the wait hook left for the loop first, in the order they came.
    std::vector<protocol::Received<Request>> requests = std::exchange(deferred_requests_, {});
    for (auto& received : request_reader_.take()) requests.push_back(std::move(received));
    protocol::for_each_well_formed(requests, "request", malformed_, [this](const auto& received) {
      if (received.message) requests_.handle(*received.message);
    });
  }

  const CoordinatorOptions options_;
  const std::atomic<bool>& stop_;
  storage::DatabaseLock database_lock_;  // first: a second coordinator on this file stops here
  const std::string coordinator_id_;
  const std::string core_version_;
  storage::ResultStore store_;
  StoreSink sink_;
  ResultBuffer buffer_;
  JobScheduler scheduler_;
  RefusalLog refusals_;
  RunningExperiments experiments_;
  protocol::Participant participant_;
  protocol::Reader<WorkerStatus> status_reader_;
  protocol::Reader<JobResult> result_reader_;
  protocol::Reader<Request> request_reader_;
  WorkerRegistry workers_;
  RequestHandler requests_;
  protocol::WaitSet waitset_;

  std::vector<protocol::Received<Request>> deferred_requests_;  // left by serve_while_waiting
  protocol::DroppedSamples malformed_{kLogComponent};
  std::int64_t stale_ = 0;
};

}  // namespace

void run_coordinator(const CoordinatorOptions& options, const std::atomic<bool>& stop) {
  Coordinator coordinator(options, stop);
  coordinator.run();
}

}  // namespace bikeofc::coordinator
