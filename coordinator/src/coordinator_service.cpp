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
#include "bikeofc/storage/database_lock.hpp"
#include "bikeofc/storage/database_waits.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "bikeofc/storage/storage_unavailable.hpp"
#include "coordinator_log.hpp"
#include "refusal_log.hpp"
#include "request_handler.hpp"
#include "round_planner.hpp"
#include "running_experiment.hpp"
#include "well_formed_samples.hpp"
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

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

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

class Coordinator final : private ExperimentControl {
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
        planner_(options.database_path, options.testing_crash_planning),
        participant_(options.deployment),
        status_reader_(participant_),
        result_reader_(participant_),
        request_reader_(participant_),
        workers_(participant_, scheduler_, refusals_, options.workers, coordinator_id_,
                 core_version_, options.testing_job_writer_failures),
        requests_(participant_, options_, coordinator_id_, core_version_, store_, scheduler_,
                  workers_, refusals_, *this),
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
    resume_unfinished();
    auto last_progress_log = Clock::now();
    while (!stop_.load()) {
      try {
        waitset_.wait(DDS_MSECS(20));
        const auto now = Clock::now();
        take_worker_statuses(now);
        take_results();
        take_requests();
        requests_.take_accepted();
        take_planned();
        expire_deadlines(now);
        refill_queue();
        assign_jobs(now);
        if (buffer_.due(now)) flush();
        finish_experiments();
        record_progress();
        if (seconds_since(last_progress_log) >= options_.progress_log_seconds) {
          log_progress();
          persist_failures();
          last_progress_log = Clock::now();
        }
      } catch (const std::exception& error) {
        // The service outlives any one bad message or failed call: log, pause, go on.
        log(std::string("error (continuing): ") + error.what());
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    flush();
    finish_experiments();
    for (auto& [id, experiment] : experiments_) resumed(*experiment);  // a clean stop is no crash
    log("stopping: " + std::to_string(malformed_) + " malformed and " +
        std::to_string(refusals_.total()) +
        " refused messages dropped; unfinished experiments resume at the next start");
  }

 private:
  // ---- experiments ------------------------------------------------------------------

  void resume_unfinished() {
    // An experiment left half accepted by a crash was never acknowledged: it goes. On a full
    // disk it cannot (a delete writes too): it stays, never resumed, until a later start,
    // and the coordinator serves on, saying why nothing can be stored.
    try {
      if (const std::int64_t discarded = store_.discard_accepting(); discarded > 0) {
        log("discarded " + std::to_string(discarded) +
            " experiment(s) whose acceptance was interrupted");
      }
    } catch (const storage::StorageUnavailable& error) {
      log(std::string("starting without space to write: ") + error.what() +
          "; experiments left accepting are discarded at a later start, results cannot be "
          "stored until there is room (`bikeofc resume` continues what fails meanwhile)");
    }
    for (const storage::ExperimentRow& row : store_.experiments()) {
      if (row.status != ExperimentStatus::queued && row.status != ExperimentStatus::running)
        continue;
      if (row.core_version == core_version_ && breaks_crash_loop(row)) continue;
      try {
        start_experiment(row);
      } catch (const spec::SpecInvalid& error) {
        const std::string why = std::string("not resumed: ") + error.what();
        log("experiment " + std::to_string(row.id) + " " + why);
        try {
          store_.set_status(row.id, ExperimentStatus::failed, why);
        } catch (const std::exception&) {  // the disk is full, say: status says why
          not_resumable_[row.id] = why;
        }
      } catch (const std::exception& error) {
        log("cannot resume experiment " + std::to_string(row.id) + ": " + error.what());
      }
    }
  }

  /// The crash-loop breaker: an adaptive experiment whose resumption has ended the coordinator
  /// (out of memory, say) max_resume_crashes starts in a row is marked failed, saying so,
  /// instead of being resumed again, so that the deployment's other experiments run.
  /// `bikeofc resume` tries it once more. True if it was marked failed.
  bool breaks_crash_loop(const storage::ExperimentRow& row) {
    // A sweep's jobs are planned a few points at a time (JobCursor): nothing to break.
    if (!std::holds_alternative<spec::ThresholdComputation>(row.computation) &&
        !std::holds_alternative<spec::BoundaryComputation>(row.computation))
      return false;
    std::int64_t attempts = 0;
    try {
      attempts = store_.count_resume_attempt(row.id);
    } catch (const std::exception& error) {
      log(std::string("cannot count the resumption (resuming anyway): ") + error.what());
      return false;
    }
    const std::int64_t crashes = attempts - 1;  // the starts before this one that resumed it
    if (crashes < options_.max_resume_crashes) return false;
    const std::string why = "resuming it ended the coordinator " + std::to_string(crashes) +
                            " times in a row (out of memory, or killed, before its first round "
                            "was planned or its first results stored); not resumed again: "
                            "`bikeofc resume " +
                            std::to_string(row.id) + "` tries once more";
    log("experiment " + std::to_string(row.id) + " (" + row.name + ") failed: " + why);
    try {
      store_.set_status(row.id, ExperimentStatus::failed, why);
    } catch (const std::exception&) {
      not_resumable_[row.id] = why;
    }
    return true;
  }

  /// Its resumption got through: the breaker's count starts again.
  void resumed(Experiment& experiment) {
    if (!experiment.resuming) return;
    try {
      store_.clear_resume_attempts(experiment.id);
      experiment.resuming = false;
    } catch (const std::exception&) {
      // Left for the next chance (a full disk refuses this too).
    }
  }

  /// Starts (or restarts) a stored experiment from its spec and its stored results.
  /// @throws std::invalid_argument if it cannot run here (another core version).
  void start_experiment(const storage::ExperimentRow& row) {
    if (row.core_version != core_version_) {
      const std::string why =
          "experiment " + std::to_string(row.id) + " was started by core " + row.core_version +
          " and this coordinator and its workers run core " + core_version_ +
          "; resume it with a build of that core (its results never mix versions)";
      not_resumable_[row.id] = why;
      throw std::invalid_argument(why);
    }
    // A stored spec was accepted once; do not refuse it now for its size. What planning it
    // costs is checked again: a spec an older build accepted must not take this coordinator
    // down at every start.
    spec::SpecLimits generous;
    generous.max_results_per_experiment = std::numeric_limits<std::int64_t>::max();
    generous.max_points = std::numeric_limits<std::int64_t>::max();
    generous.max_planning_bytes = options_.limits.max_planning_bytes;
    generous.max_planning_evaluations = options_.limits.max_planning_evaluations;
    spec::ExperimentSpec experiment = spec::parse_experiment(json::parse(row.spec_json), generous);
    log("resuming experiment " + std::to_string(row.id) + " (" + row.name + "): " +
        std::to_string(row.results_done) + " of " + std::to_string(experiment.results_total()) +
        " " + spec::results_noun(experiment.computation) + " stored, " +
        std::to_string(experiment.results_total() - row.results_done) + " to run");
    const bool adaptive = is_adaptive(experiment);
    add_experiment(row.id, std::move(experiment), row.results_done);
    experiments_[row.id]->resuming = adaptive;
  }

  void add_experiment(std::int64_t id, spec::ExperimentSpec spec, std::int64_t results_stored) {
    auto experiment = std::make_unique<Experiment>();
    experiment->id = id;
    experiment->results_total = spec.results_total();
    experiment->results_stored = results_stored;
    // A trial's estimate serves an analysis too (of the same loop; only deadlines use it).
    experiment->estimated_result_seconds = estimated_trial_seconds(spec);
    // An adaptive experiment's rounds are built, and rebuilt from the stored results, by the
    // RoundPlanner at its first refill_queue.
    if (!is_adaptive(spec)) {
      experiment->cursor = std::make_unique<JobCursor>(
          id, spec,
          JobCursor::Stored{[this, id](std::int64_t begin, std::int64_t end) {
                              return store_.stored_trial_keys(id, begin, end);
                            },
                            [this, id](std::int64_t begin, std::int64_t end) {
                              return store_.analysed_points(id, begin, end);
                            }});
    }
    experiment->spec = std::move(spec);
    not_resumable_.erase(id);
    experiments_[id] = std::move(experiment);
  }

  /// Keeps enough jobs queued for every slot and a margin, planning them lazily: first each
  /// experiment with jobs to plan up to an equal share of that (so that the scheduler's fair
  /// share has every experiment's jobs to choose from, however large the oldest), then the
  /// rest oldest experiment first.
  void refill_queue() {
    const std::size_t slots = workers_.accepted_slots();
    const std::size_t target = 2 * slots + 64;
    std::size_t planning = 0;
    for (const auto& [id, experiment] : experiments_)
      planning += experiment->failure || experiment->planned() ? 0 : 1;
    if (planning == 0) return;
    const std::size_t share = (target + planning - 1) / planning;
    for (const bool shared : {true, false}) {
      for (auto& [id, experiment] : experiments_) {
        // The shares may pass the target (by the jobs the oldest queued before): each
        // experiment gets its share all the same.
        if (!shared && scheduler_.queued() >= target) return;
        if (experiment->failure || experiment->planned()) continue;
        if (!experiment->cursor) {
          plan_rounds(*experiment);
          continue;
        }
        const std::size_t queued = static_cast<std::size_t>(scheduler_.queued_jobs(id));
        const std::size_t room =
            shared ? (queued < share ? share - queued : 0) : target - scheduler_.queued();
        if (room > 0)
          scheduler_.enqueue(experiment->cursor->next(room), experiment->estimated_result_seconds);
      }
    }
  }

  /// An adaptive experiment's next rounds, once every job of its current ones is stored: the
  /// rounds are planned from the database alone (AdaptiveRounds), so a restarted coordinator
  /// continues as this one would have, re-publishing the jobs of an incomplete round. The
  /// planning runs on the RoundPlanner's thread; take_planned() collects it.
  void plan_rounds(Experiment& experiment) {
    if (experiment.planning) return;
    if (scheduler_.queued_jobs(experiment.id) > 0 || scheduler_.outstanding_jobs(experiment.id) > 0)
      return;
    if (buffer_.waiting(experiment.id) > 0) flush();
    if (experiment.failure || buffer_.waiting(experiment.id) > 0) return;
    experiment.planning = true;
    planner_.plan(experiment.id, experiment.spec, std::move(experiment.rounds));
  }

  void take_planned() {
    for (RoundPlanner::Planned& planned : planner_.take_finished()) {
      Experiment* experiment = find_experiment(planned.experiment_id);
      if (!experiment) continue;  // cancelled meanwhile
      experiment->planning = false;
      experiment->rounds = std::move(planned.rounds);
      if (planned.error) {
        fail_experiment(*experiment, "planning its next round failed: " + *planned.error);
        continue;
      }
      resumed(*experiment);
      if (!experiment->failure)
        scheduler_.enqueue(planned.jobs, experiment->estimated_result_seconds);
    }
  }

  /// An experiment with nothing left to plan, queued, outstanding or waiting to be stored
  /// is finished.
  void finish_experiments() {
    for (auto it = experiments_.begin(); it != experiments_.end();) {
      Experiment& experiment = *it->second;
      if (experiment.failure || !experiment.planned() ||
          scheduler_.queued_jobs(experiment.id) > 0 ||
          scheduler_.outstanding_jobs(experiment.id) > 0) {
        ++it;
        continue;
      }
      if (buffer_.waiting(experiment.id) > 0) flush();
      if (experiment.failure || buffer_.waiting(experiment.id) > 0) {
        ++it;
        continue;
      }
      const ExperimentStatus status =
          experiment.results_failed > 0 ? ExperimentStatus::failed : ExperimentStatus::done;
      try {
        store_.set_status(experiment.id, status);
      } catch (const std::exception& error) {
        // Every result is stored, but not that it is finished (a full disk, say): failed,
        // saying why (persist_failures stores that once it can), and a resume finishes it.
        fail_experiment(experiment, "storing its status " +
                                        std::string(storage::to_string(status)) +
                                        " failed: " + error.what());
        ++it;
        continue;
      }
      log("experiment " + std::to_string(experiment.id) + " (" + experiment.spec.name + ") " +
          std::string(storage::to_string(status)) + ": " +
          std::to_string(experiment.results_stored) + " " +
          spec::results_noun(experiment.spec.computation) + " stored, " +
          std::to_string(experiment.results_failed) + " failed, " +
          std::to_string(static_cast<long long>(seconds_since(experiment.since) * 1000)) + " ms");
      it = experiments_.erase(it);
    }
  }

  /// Fails an experiment for good, e.g. because its results cannot be stored: nothing more
  /// runs for it; status shows `why` until a resume request starts it again.
  void fail_experiment(Experiment& experiment, const std::string& why) {
    if (experiment.failure) return;
    log("experiment " + std::to_string(experiment.id) + " (" + experiment.spec.name +
        ") failed: " + why + "; its stored results are kept, `bikeofc resume " +
        std::to_string(experiment.id) + "` continues it");
    experiment.failure = why;
    scheduler_.drop_experiment(experiment.id);
    buffer_.discard(experiment.id);
    persist_failures();
  }

  /// Records failed experiments' status in the store, retried until it works (a full disk
  /// may refuse that too; the experiment then shows as failed here and stays resumable).
  void persist_failures() {
    for (auto& [id, experiment] : experiments_) {
      if (!experiment->failure || experiment->failure_persisted) continue;
      try {
        store_.set_status(id, ExperimentStatus::failed, *experiment->failure);
        experiment->failure_persisted = true;
      } catch (const std::exception&) {
        // Left for the next attempt.
      }
    }
  }

  void record_progress() {
    const auto now = Clock::now();
    for (auto& [id, experiment] : experiments_) {
      auto& progress = experiment->progress;
      if (!progress.empty() && now - progress.back().first < std::chrono::milliseconds(250))
        continue;
      progress.emplace_back(now, experiment->results_stored);
      while (progress.size() > 2 && now - progress.front().first > std::chrono::seconds(10))
        progress.pop_front();
    }
  }

  void log_progress() {
    for (const auto& [id, experiment] : experiments_) {
      if (experiment->failure) continue;
      log("experiment " + std::to_string(id) + ": " + std::to_string(experiment->results_stored) +
          "/" + std::to_string(experiment->results_total) + " " +
          spec::results_noun(experiment->spec.computation) + ", " +
          std::to_string(static_cast<long long>(experiment->rate())) + "/s, " +
          std::to_string(scheduler_.active_workers()) + " workers");
    }
  }

  Experiment* find_experiment(std::int64_t id) {
    auto it = experiments_.find(id);
    return it == experiments_.end() ? nullptr : it->second.get();
  }

  // ExperimentControl, for the request handler.
  const Experiment* running(std::int64_t id) const override {
    auto it = experiments_.find(id);
    return it == experiments_.end() ? nullptr : it->second.get();
  }
  const std::string* why_not_resumable(std::int64_t id) const override {
    auto it = not_resumable_.find(id);
    return it == not_resumable_.end() ? nullptr : &it->second;
  }
  void add_accepted(std::int64_t id, spec::ExperimentSpec spec) override {
    add_experiment(id, std::move(spec), 0);
  }

  // ---- workers ----------------------------------------------------------------------

  /// Every status goes to the registry, which judges it by its sender first; a worker is
  /// gone when its participant has no status writer left (it left, or its lease expired).
  void take_worker_statuses(Clock::time_point now) {
    bool instance_ended = false;
    take_well_formed(status_reader_, "worker status", malformed_, [&](const auto& received) {
      if (!received.alive) instance_ended = true;
      if (received.message) workers_.on_status(*received.message, received.sender, now);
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
      Experiment* experiment = find_experiment(placement.job.experiment_id);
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
      if (!experiment->started) {
        experiment->started = true;
        try {
          store_.set_status(experiment->id, ExperimentStatus::running);
        } catch (const std::exception& error) {
          log(std::string("cannot mark the experiment running: ") + error.what());
        }
      }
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
      if (expiry.given_up) give_up(*expiry.given_up);
    }
  }

  void give_up(const GivenUp& given_up) {
    const Job& job = given_up.job;
    log("job failed for good after " + std::to_string(given_up.attempts) +
        " attempts, experiment " + std::to_string(job.experiment_id) + " point " +
        std::to_string(job.point) + " " + protocol::to_string(job.work) + ": " + given_up.error);
    Experiment* experiment = find_experiment(job.experiment_id);
    if (!experiment || experiment->failure) return;
    try {
      // The store keeps a failed analysis as first_trial 0, count 1 (schemas/results.sql).
      const auto* trials = std::get_if<protocol::TrialRange>(&job.work);
      store_.record_failed_job(job.experiment_id, job.point, trials ? trials->first_trial : 0,
                               protocol::result_count(job.work), given_up.error);
    } catch (const std::exception& store_error) {
      // Unrecorded, the job would be missing without a reason (and the experiment would run
      // on with every later record failing too, a full disk saying nothing): it fails,
      // saying why, and `bikeofc resume` runs the job again.
      fail_experiment(*experiment,
                      std::string("recording a failed job failed: ") + store_error.what());
      return;
    }
    experiment->results_failed += protocol::result_count(job.work);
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
      const std::size_t taken = take_well_formed(
          result_reader_, "job result", malformed_,
          [this](const auto& received) {
            if (received.message) handle_result(*received.message, received.sender);
          },
          results_per_take);
      if (buffer_.waiting() >= 8 * options_.flush_rows) flush();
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
    Experiment* experiment = find_experiment(job.experiment_id);
    if (!experiment || experiment->failure) return;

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
      const core::PointSpec& point = experiment->point_spec(job.point);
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
    if (!error.empty()) {
      const int attempt = settled.attempts + 1;
      if (auto given_up = scheduler_.job_failed(std::move(settled), result.worker_id, error)) {
        give_up(*given_up);
      } else {
        log("job failed on " + result.worker_name + " (attempt " + std::to_string(attempt) +
            " of " + std::to_string(options_.scheduling.max_attempts) + "), experiment " +
            std::to_string(job.experiment_id) + " point " + std::to_string(job.point) + " " +
            protocol::to_string(job.work) + ": " + error + "; retrying");
      }
      return;
    }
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
      row.seed = experiment->spec.seed;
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

  void flush() {
    for (const FlushResult& flushed : buffer_.flush()) {
      Experiment* experiment = find_experiment(flushed.experiment_id);
      if (!experiment) continue;
      experiment->results_stored += flushed.stored;
      if (flushed.stored > 0) resumed(*experiment);
      if (flushed.failure) {
        fail_experiment(*experiment, "storing " + std::to_string(flushed.attempted) +
                                         " results failed: " + *flushed.failure);
      }
    }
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
    for_each_well_formed(requests, "request", malformed_, [this](const auto& received) {
      if (received.message) requests_.handle(*received.message);
    });
  }

  std::string cancel(std::int64_t id) override {
    Experiment* experiment = find_experiment(id);
    if (!experiment || experiment->failure) {
      const auto row = store_.experiment(id);
      if (!row) throw std::invalid_argument("no experiment " + std::to_string(id));
      throw std::invalid_argument(
          "experiment " + std::to_string(id) + " is " +
          std::string(storage::to_string(experiment ? ExperimentStatus::failed : row->status)) +
          ", not running");
    }
    flush();
    scheduler_.drop_experiment(id);
    buffer_.discard(id);
    store_.set_status(id, ExperimentStatus::cancelled);
    const std::int64_t done = experiment->results_stored;
    const std::string results = spec::results_noun(experiment->spec.computation);
    // Outstanding jobs finish on their workers; their results are refused on arrival.
    experiments_.erase(id);
    return json{{"cancelled", id},
                {storage::progress_key::results, results},
                {storage::progress_key::results_done, done}}
        .dump();
  }

  std::string resume(std::int64_t id) override {
    if (Experiment* live = find_experiment(id); live && !live->failure) {
      throw std::invalid_argument("experiment " + std::to_string(id) + " is running already");
    }
    const auto row = store_.experiment(id);
    if (!row) throw std::invalid_argument("no experiment " + std::to_string(id));
    if (row->status == ExperimentStatus::done) {
      throw std::invalid_argument("experiment " + std::to_string(id) + " is done");
    }
    if (row->status == ExperimentStatus::accepting) {
      throw std::invalid_argument("experiment " + std::to_string(id) + " was never accepted");
    }
    experiments_.erase(id);
    store_.set_status(
        id, ExperimentStatus::queued);  // throws if the disk is still full: say so, change nothing
    auto stored = *store_.experiment(id);
    start_experiment(stored);
    return json{{"resumed", id},
                {storage::progress_key::results, spec::results_noun(stored.computation)},
                {storage::progress_key::results_done, stored.results_done},
                {storage::progress_key::results_total, stored.results_total}}
        .dump();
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
  RoundPlanner planner_;
  protocol::Participant participant_;
  protocol::Reader<WorkerStatus> status_reader_;
  protocol::Reader<JobResult> result_reader_;
  protocol::Reader<Request> request_reader_;
  WorkerRegistry workers_;
  RequestHandler requests_;
  protocol::WaitSet waitset_;

  std::map<std::int64_t, std::unique_ptr<Experiment>> experiments_;
  std::map<std::int64_t, std::string> not_resumable_;           // experiment id -> why
  std::vector<protocol::Received<Request>> deferred_requests_;  // left by serve_while_waiting
  std::int64_t malformed_ = 0;
  std::int64_t stale_ = 0;
};

}  // namespace

void run_coordinator(const CoordinatorOptions& options, const std::atomic<bool>& stop) {
  Coordinator coordinator(options, stop);
  coordinator.run();
}

}  // namespace bikeofc::coordinator
