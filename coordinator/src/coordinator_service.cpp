#include "bikeofc/coordinator/coordinator_service.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "bikeofc/coordinator/adaptive_rounds.hpp"
#include "bikeofc/coordinator/job_plan.hpp"
#include "bikeofc/coordinator/result_buffer.hpp"
#include "bikeofc/coordinator/result_checks.hpp"
#include "bikeofc/coordinator/worker_roster.hpp"
#include "bikeofc/core/build_info.hpp"
#include "bikeofc/protocol/endpoints.hpp"
#include "bikeofc/protocol/process_identity.hpp"
#include "bikeofc/protocol/service_log.hpp"
#include "bikeofc/storage/database_lock.hpp"
#include "bikeofc/storage/database_waits.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "bikeofc/storage/storage_unavailable.hpp"
#include "experiment_intake.hpp"
#include "round_planner.hpp"

namespace bikeofc::coordinator {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;
using protocol::JobAssignment;
using protocol::JobResult;
using protocol::Reply;
using protocol::ReplyStatus;
using protocol::Request;
using protocol::RequestKind;
using protocol::WorkerStatus;
using storage::ExperimentStatus;

void log(const std::string& text) { protocol::log_line("coordinator", text); }

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Counts refused messages by reason and logs the first few of each, then every 1000th:
/// a flood of forged results must not flood the log.
class RefusalLog {
 public:
  void refused(const std::string& reason, const std::string& detail) {
    const std::int64_t count = ++counts_[reason];
    if (count <= 10 || count % 1000 == 0) {
      log("refused (" + reason + ", " + std::to_string(count) + " so far): " + detail);
    }
  }
  json summary() const { return json(counts_); }
  std::int64_t total() const {
    std::int64_t total = 0;
    for (const auto& [reason, count] : counts_) total += count;
    return total;
  }

 private:
  std::map<std::string, std::int64_t> counts_;
};

/// One experiment the coordinator is running (or has just failed, for status to show).
struct Experiment {
  std::int64_t id = 0;
  spec::ExperimentSpec spec;
  std::unique_ptr<JobCursor> cursor;  // of a trials or stability experiment
  // Of a threshold or boundary experiment: built by the RoundPlanner at the first planning,
  // and away at the planner's while `planning`.
  std::unique_ptr<AdaptiveRounds> rounds;
  bool planning = false;
  // Resumed, and not yet through it (its first round planned or its first results stored):
  // counted in the store's resume_attempts until then (the crash-loop breaker).
  bool resuming = false;
  // In results of the experiment's kind (trials, or points analysed).
  std::int64_t results_total = 0;
  std::int64_t results_stored = 0;  // rows in the database: progress counts these only
  std::int64_t results_failed = 0;
  double estimated_result_seconds = 1e-3;
  bool started = false;  // status set to running
  /// No more jobs to plan: every job of a sweep planned, or every threshold stopped and every
  /// boundary traced (or, as a job of its rounds failed for good, none of them can be
  /// completed).
  bool planned() const {
    if (cursor) return cursor->done();
    return results_failed > 0 || (!planning && rounds && rounds->done());
  }
  std::optional<std::string> failure;  // failed for good (e.g. the disk is full)
  bool failure_persisted = false;
  Clock::time_point since = Clock::now();
  std::deque<std::pair<Clock::time_point, std::int64_t>> progress;  // (time, results_stored)
  // The JSON of the last point shipped: consecutive jobs are mostly of the same point.
  std::int64_t cached_point = -1;
  std::string cached_point_json;
  core::PointSpec cached_point_spec;

  const core::PointSpec& point_spec(std::int64_t point) {
    if (point != cached_point) {
      cached_point_spec = spec.point(point).point;
      cached_point_json = spec::point_to_json(cached_point_spec).dump();
      cached_point = point;
    }
    return cached_point_spec;
  }
  const std::string& point_json(std::int64_t point) {
    point_spec(point);
    return cached_point_json;
  }
  double rate() const {  // results per second over the last ~10 s
    if (progress.size() < 2) return 0.0;
    const double dt =
        std::chrono::duration<double>(progress.back().first - progress.front().first).count();
    return dt > 0 ? static_cast<double>(progress.back().second - progress.front().second) / dt
                  : 0.0;
  }
};

/// The DDS side of a worker: its partition's job writer, and what we learned of it.
struct WorkerLink {
  WorkerStatus status;
  std::uint64_t sender = 0;  // its DDS participant
  bool accepted = false;
  bool matched = false;  // its job reader matched our writer in its partition
  std::string refusal;   // why it is not accepted (another core version), for status and workers
  std::unique_ptr<protocol::Writer<JobAssignment>> job_writer;
};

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
        intake_(options.database_path, options.limits, core_version_),
        planner_(options.database_path, options.testing_crash_planning),
        participant_(options.deployment),
        status_reader_(participant_),
        result_reader_(participant_),
        request_reader_(participant_),
        reply_writer_(participant_),
        notice_writer_(participant_),
        waitset_(participant_),
        roster_(options.workers),
        testing_job_writer_failures_(options.testing_job_writer_failures) {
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
        take_accepted();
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
    std::size_t slots = 0;
    for (const auto& [id, link] : workers_)
      slots += link.accepted ? static_cast<std::size_t>(link.status.slots) : 0;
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

  // ---- workers ----------------------------------------------------------------------

  /// Every status is judged by its sender first (WorkerRoster): nothing another
  /// participant writes in a worker's name, a "stopping" or a disposed instance included,
  /// changes that worker.
  void take_worker_statuses(Clock::time_point now) {
    bool instance_ended = false;
    for (auto& received : status_reader_.take()) {
      if (!received.malformed.empty()) {
        ++malformed_;
        log("dropped a malformed worker status: " + received.malformed);
        continue;
      }
      if (!received.alive) instance_ended = true;
      if (!received.message) continue;
      const WorkerStatus& status = *received.message;
      const bool stopping = status.state == protocol::WorkerState::stopping;
      const StatusDecision decision =
          roster_.on_status(status.worker_id, received.sender, stopping);
      switch (decision) {
        case StatusDecision::join:
          worker_joined(status, received.sender);
          break;
        case StatusDecision::update:
          worker_updated(status, now);
          break;
        case StatusDecision::leave:
          worker_gone(status.worker_id, "is stopping");
          break;
        case StatusDecision::foreign:
        case StatusDecision::too_many_ids:
          refusals_.refused(to_string(decision), "worker id " + status.worker_id + " (" +
                                                     status.worker_name + ", " +
                                                     (stopping ? "stopping" : "ready") + ")");
          break;
        case StatusDecision::unknown_sender:
          break;  // its writer is already gone: never trusted with work
      }
    }
    // A worker is gone when its participant has no status writer left (it left, or its
    // lease expired); checked when an instance ended and every second besides.
    if (instance_ended || now - last_liveness_check_ >= std::chrono::seconds(1)) {
      last_liveness_check_ = now;
      for (const std::string& worker_id : roster_.departed(status_reader_.matched_participants())) {
        worker_gone(worker_id, "is gone (left, or its lease expired)");
      }
    }
  }

  void worker_updated(const WorkerStatus& status, Clock::time_point now) {
    auto it = workers_.find(status.worker_id);
    if (it == workers_.end()) return;
    WorkerLink& link = it->second;
    link.status = status;
    if (link.accepted) {
      scheduler_.add_worker(status.worker_id, status.worker_name,
                            roster_.usable_slots(status.slots), link.sender);
      scheduler_.report_progress(status.worker_id, status.progress, now);
    }
  }

  void worker_joined(const WorkerStatus& status, std::uint64_t sender) {
    WorkerLink& link = workers_[status.worker_id];
    link.status = status;
    link.sender = sender;
    if (status.core_version != core_version_) {
      const std::string message = "core version " + status.core_version +
                                  " differs from the coordinator's " + core_version_ +
                                  "; results of different core versions are never mixed";
      log("rejecting worker " + status.worker_name + " (" + status.worker_id + "): " + message);
      link.refusal = message;
      protocol::WorkerNotice notice;
      notice.worker_id = status.worker_id;
      notice.coordinator_id = coordinator_id_;
      notice.kind = protocol::NoticeKind::rejected;
      notice.message = message;
      try {
        notice_writer_.write(notice);
      } catch (const std::exception& error) {
        log(std::string("cannot send the rejection: ") + error.what());
      }
      return;
    }
    if (status.build_flags != core::build_flags()) {
      // Accepted (the core version matches), but say so: bit-identical results across
      // workers hold only between identical builds. Every trial row records its flags.
      log("note: worker " + status.worker_name + " was built with [" + status.build_flags +
          "], the coordinator with [" + core::build_flags() + "]");
    }
    try {
      if (testing_job_writer_failures_ > 0) {
        --testing_job_writer_failures_;
        throw protocol::DdsError("dds_create_writer: failed (BIKEOFC_TESTING_FAIL_JOB_WRITERS)");
      }
      link.job_writer = std::make_unique<protocol::Writer<JobAssignment>>(
          participant_, protocol::partition_for_worker(status.worker_id));
    } catch (const std::exception& error) {
      // Refused whole, not half admitted: it is admitted when it next announces itself
      // (workers re-announce at least every few seconds).
      log("refusing worker " + status.worker_name + " (" + status.worker_id +
          ") for now: cannot create its job writer: " + error.what());
      refusals_.refused("no job writer for a worker", "worker id " + status.worker_id);
      workers_.erase(status.worker_id);
      roster_.remove(status.worker_id);
      return;
    }
    link.accepted = true;
    const std::int32_t slots = roster_.usable_slots(status.slots);
    scheduler_.add_worker(status.worker_id, status.worker_name, slots, sender);
    log("worker " + status.worker_name + " (" + status.worker_id + ") joined with " +
        std::to_string(slots) + " slots" +
        (slots < status.slots ? " (of " + std::to_string(status.slots) + " announced)" : ""));
  }

  void worker_gone(const std::string& worker_id, const std::string& why) {
    roster_.remove(worker_id);
    auto it = workers_.find(worker_id);
    if (it == workers_.end()) return;
    const std::size_t requeued = scheduler_.remove_worker(worker_id);
    log("worker " + it->second.status.worker_name + " (" + worker_id + ") " + why + "; " +
        std::to_string(requeued) + " unfinished jobs re-queued");
    workers_.erase(it);  // deleting its job writer also drops the worker's job instances
  }

  // ---- assignment and deadlines -------------------------------------------------------

  void assign_jobs(Clock::time_point now) {
    if (scheduler_.queued() == 0) return;
    const auto can_send = [this](const std::string& worker_id) {
      auto it = workers_.find(worker_id);
      if (it == workers_.end() || !it->second.accepted) return false;
      WorkerLink& link = it->second;
      if (!link.matched) link.matched = link.job_writer->matched_readers() > 0;
      return link.matched;
    };
    for (const Placement& placement : scheduler_.place(now, can_send)) {
      Experiment* experiment = find_experiment(placement.job.experiment_id);
      WorkerLink& link = workers_.at(placement.worker_id);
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
      std::string worker = expiry.placement.worker_id;
      if (auto it = workers_.find(worker); it != workers_.end())
        worker = it->second.status.worker_name;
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
      const auto taken = result_reader_.take(results_per_take);
      for (const auto& received : taken) {
        if (!received.malformed.empty()) {
          ++malformed_;
          log("dropped a malformed job result: " + received.malformed);
          continue;
        }
        if (received.message) handle_result(*received.message, received.sender);
      }
      if (buffer_.waiting() >= 8 * options_.flush_rows) flush();
      if (taken.size() < results_per_take) break;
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
  /// are answered, status from a read-only connection of its own (WAL readers do not wait
  /// for a writer; the waiting connection must not be used); every other request waits for
  /// the loop, in order (take_requests).
  void serve_while_waiting() {
    for (auto& received : request_reader_.take()) {
      const Request* request = received.message ? &*received.message : nullptr;
      if (request == nullptr || replies_by_request_.contains(request->request_id) ||
          (request->kind != RequestKind::status && request->kind != RequestKind::workers)) {
        deferred_requests_.push_back(std::move(received));
        continue;
      }
      Reply reply;
      reply.request_id = request->request_id;
      reply.coordinator_id = coordinator_id_;
      try {
        if (!waiting_store_) {
          waiting_store_ = std::make_unique<storage::ResultStore>(options_.database_path,
                                                                  storage::OpenMode::read_only);
        }
        reply.text = request->kind == RequestKind::status
                         ? status(request->experiment_id, *waiting_store_)
                         : workers();
      } catch (const std::invalid_argument& error) {
        reply.status = ReplyStatus::invalid;
        reply.message = error.what();
      } catch (const std::exception& error) {
        reply.status = ReplyStatus::error;
        reply.message = error.what();
      }
      send_reply(reply);
    }
  }

  void take_requests() {
    // Those the wait hook left for the loop first, in the order they came.
    std::vector<protocol::Received<Request>> requests = std::exchange(deferred_requests_, {});
    for (auto& received : request_reader_.take()) requests.push_back(std::move(received));
    for (auto& received : requests) {
      if (!received.malformed.empty()) {
        ++malformed_;
        log("dropped a malformed request: " + received.malformed);
        continue;
      }
      if (!received.message) continue;
      const Request& request = *received.message;
      // A client repeats a request it got no reply to: answer it again, do not redo it.
      if (auto done = replies_by_request_.find(request.request_id);
          done != replies_by_request_.end()) {
        send_reply(done->second);
        continue;
      }
      if (request.kind == RequestKind::submit) {
        if (!intake_.pending(request.request_id)) {
          log("request " + request.request_id + " from " + request.client + ": submit (" +
              std::to_string(request.text.size()) + " bytes)");
          intake_.submit(request.request_id, request.text,
                         request.experiment_id == protocol::kSubmitFreshCopies);
        }
        continue;  // answered when the intake has accepted it
      }
      Reply reply;
      reply.request_id = request.request_id;
      reply.coordinator_id = coordinator_id_;
      try {
        switch (request.kind) {
          case RequestKind::submit:
            break;
          case RequestKind::cancel:
            reply.text = cancel(request.experiment_id);
            break;
          case RequestKind::resume:
            reply.text = resume(request.experiment_id);
            break;
          case RequestKind::status:
            reply.text = status(request.experiment_id, store_);
            break;
          case RequestKind::workers:
            reply.text = workers();
            break;
        }
      } catch (const std::invalid_argument& error) {  // bad arguments
        reply.status = ReplyStatus::invalid;
        reply.message = error.what();
      } catch (const std::exception& error) {
        reply.status = ReplyStatus::error;
        reply.message = error.what();
      }
      if (request.kind == RequestKind::cancel || request.kind == RequestKind::resume) {
        log("request " + request.request_id + " from " + request.client + ": " +
            (reply.status == ReplyStatus::ok ? reply.text : reply.message));
        remember_reply(reply);
      }
      send_reply(reply);
    }
  }

  void take_accepted() {
    for (ExperimentIntake::Finished& finished : intake_.take_finished()) {
      Reply reply;
      reply.request_id = finished.request_id;
      reply.coordinator_id = coordinator_id_;
      // Every experiment of the file in its order: stored now, or stored before (the same
      // spec: already done, or continued; ExperimentIntake::Existing).
      std::map<std::size_t, std::int64_t> by_index;
      json already_done = json::array();
      json continued = json::array();
      for (const ExperimentIntake::Existing& existing : finished.existing) {
        by_index[existing.index] = existing.id;
        if (existing.done) {
          log("experiment " + std::to_string(existing.id) +
              ": submitted again, already done (its results answer the submission)");
          already_done.push_back(existing.id);
          continue;
        }
        continued.push_back(existing.id);
        if (Experiment* live = find_experiment(existing.id); live && !live->failure) {
          log("experiment " + std::to_string(existing.id) + ": submitted again, running already");
          continue;
        }
        try {
          log("experiment " + std::to_string(existing.id) +
              ": submitted again, continuing it: " + resume(existing.id));
        } catch (const std::exception& error) {
          reply.status = ReplyStatus::error;
          reply.message = "experiment " + std::to_string(existing.id) +
                          " of this spec cannot be continued: " + error.what();
        }
      }
      for (std::size_t i = 0; i < finished.experiments.size(); ++i)
        by_index[finished.indexes[i]] = finished.experiments[i].id;
      json ids = json::array();
      for (const auto& [index, id] : by_index) ids.push_back(id);
      for (auto& [id, experiment] : finished.experiments) {
        log("experiment " + std::to_string(id) + " (" + experiment.name +
            "): " + std::to_string(experiment.point_count()) + " points, " +
            (std::holds_alternative<spec::TrialsComputation>(experiment.computation)
                 ? std::to_string(experiment.results_total()) + " trials in jobs of up to " +
                       std::to_string(job_size_for(experiment))
             : std::holds_alternative<spec::ThresholdComputation>(experiment.computation)
                 ? "up to " + std::to_string(experiment.results_total()) + " trials in rounds"
             : std::holds_alternative<spec::BoundaryComputation>(experiment.computation)
                 ? "the analyses a boundary trace asks for, level by level"
                 : std::string("one analysis each")));
        add_experiment(id, std::move(experiment), 0);
      }
      if (!finished.error.empty()) {
        reply.status = finished.invalid ? ReplyStatus::invalid : ReplyStatus::error;
        reply.message = finished.error;
        if (!ids.empty()) reply.message += " (experiments " + ids.dump() + " were stored and run)";
      }
      // The database, for the client to print an already done experiment's results from.
      reply.text = json{{"experiments", ids},
                        {"already_done", already_done},
                        {"continued", continued},
                        {"database", options_.database_path}}
                       .dump();
      log("request " + reply.request_id + ": " +
          (reply.status == ReplyStatus::ok ? reply.text : reply.message));
      remember_reply(reply);
      send_reply(reply);
    }
  }

  void remember_reply(const Reply& reply) {
    replies_by_request_[reply.request_id] = reply;
    reply_order_.push_back(reply.request_id);
    if (reply_order_.size() > 1024) {
      replies_by_request_.erase(reply_order_.front());
      reply_order_.pop_front();
    }
  }

  void send_reply(const Reply& reply) {
    try {
      reply_writer_.write(reply);
    } catch (const std::exception& error) {
      log(std::string("cannot send a reply: ") + error.what());
    }
  }

  std::string cancel(std::int64_t id) {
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

  std::string resume(std::int64_t id) {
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

  /// `store`: the coordinator's own, or while that waits for a lock the wait hook's.
  std::string status(std::int64_t id, storage::ResultStore& store) {
    json list = json::array();
    for (const storage::ExperimentRow& row : store.experiments()) {
      if (id != 0 && row.id != id) continue;
      namespace key = storage::progress_key;
      json entry = storage::progress_json(row);
      entry[key::rate] = 0.0;
      if (const Experiment* live = find_experiment(row.id)) {
        entry[key::results_done] = live->results_stored;
        entry[key::results_failed] = live->results_failed;
        entry[key::rate] = live->rate();
        entry.erase(key::message);
        if (live->failure) {
          entry[key::status] = storage::to_string(ExperimentStatus::failed);
          entry[key::message] = *live->failure;
        }
      } else {
        // Stored running, but this coordinator does not run it (another core version's):
        // interrupted, as a reader of the database without a coordinator sees it.
        entry[key::status] = storage::to_string(
            storage::reported_status(row.status, row.results_done, /*coordinator_open=*/false));
        if (row.status_message.empty()) {
          if (auto why = not_resumable_.find(row.id); why != not_resumable_.end())
            entry[key::message] = why->second;
        }
      }
      if (entry[key::results_failed].get<std::int64_t>() > 0)
        entry[key::failed_jobs] = storage::failed_jobs_json(store.failed_jobs(row.id));
      list.push_back(std::move(entry));
    }
    if (id != 0 && list.empty()) throw std::invalid_argument("no experiment " + std::to_string(id));
    const storage::DatabaseWaits waits = storage::database_waits();
    return json{{"workers", scheduler_.active_workers()},
                {"workers_quarantined", scheduler_.quarantined_workers()},
                {"database",
                 {{"waiting", waits.waiting},
                  {"waiting_seconds", waits.waiting_seconds},
                  {"waits", waits.waits},
                  {"waited_seconds", waits.waited_seconds}}},
                {"blocked_slots", scheduler_.blocked_slots()},
                {"workers_refused", refused_workers()},
                {"stuck_jobs", stuck_jobs()},
                {"refused_messages", refusals_.summary()},
                {"experiments", list}}
        .dump();
  }

  /// A placement for status and workers: its job ("work" as protocol::to_string says it,
  /// and for trials "first_trial" and "count") and how far it got.
  static json placement_json(const Job& job, const PlacementView& placed) {
    json entry{{"experiment", job.experiment_id},
               {"point", job.point},
               {"work", protocol::to_string(job.work)},
               {"trials_done", placed.trials_done},
               {"running_seconds", placed.running_seconds},
               {"seconds_to_deadline", placed.seconds_to_deadline}};
    if (const auto* trials = std::get_if<protocol::TrialRange>(&job.work)) {
      entry["first_trial"] = trials->first_trial;
      entry["count"] = trials->count;
    }
    return entry;
  }

  /// Placements with less than a third of their allowance left, or overdue.
  json stuck_jobs() const {
    json stuck = json::array();
    for (const WorkerView& worker : scheduler_.workers(Clock::now())) {
      for (const PlacementView& current : worker.current) {
        if (current.seconds_to_deadline > options_.scheduling.deadlines.floor_seconds / 3) continue;
        const Job& job = current.placement.job;
        json entry = placement_json(job, current);
        entry["worker"] = worker.name;
        stuck.push_back(std::move(entry));
      }
    }
    return stuck;
  }

  /// The workers refused (another core version) with the reason, as workers() lists them.
  json refused_workers() const {
    json list = json::array();
    for (const auto& [id, link] : workers_) {
      if (link.accepted) continue;
      const std::string& name = link.status.worker_name;
      list.push_back({{"id", id},
                      {"name", name},
                      {"host", name.substr(0, name.rfind(':'))},
                      {"slots", link.status.slots},
                      {"blocked_slots", 0},
                      {"jobs_done", 0},
                      {"trials", 0},
                      {"analyses", 0},
                      {"trials_executed", link.status.trials_executed},
                      {"deadlines_missed", 0},
                      {"state", "refused"},
                      {"reason", link.refusal},
                      {"current", json::array()}});
    }
    return list;
  }

  std::string workers() const {
    json list = json::array();
    for (const WorkerView& worker : scheduler_.workers(Clock::now())) {
      json current = json::array();
      for (const PlacementView& placed : worker.current) {
        const Job& job = placed.placement.job;
        current.push_back(placement_json(job, placed));
      }
      const auto link = workers_.find(worker.worker_id);
      const std::string host = worker.name.substr(0, worker.name.rfind(':'));
      list.push_back(
          {{"id", worker.worker_id},
           {"name", worker.name},
           {"host", host},
           {"slots", worker.slots},
           {"blocked_slots", worker.blocked_slots},
           {"jobs_done", worker.jobs_done},
           {"trials", worker.trials},
           {"analyses", worker.analyses},
           {"trials_executed", link != workers_.end() ? link->second.status.trials_executed : 0},
           {"deadlines_missed", worker.deadlines_missed},
           {"state", worker.blocked_slots > 0 && worker.state == WorkerState::active
                         ? "blocked"
                         : to_string(worker.state)},
           {"current", current}});
    }
    for (const json& refused : refused_workers()) list.push_back(refused);
    return json{{"coordinator", coordinator_id_}, {"workers", list}}.dump();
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
  ExperimentIntake intake_;
  RoundPlanner planner_;
  protocol::Participant participant_;
  protocol::Reader<WorkerStatus> status_reader_;
  protocol::Reader<JobResult> result_reader_;
  protocol::Reader<Request> request_reader_;
  protocol::Writer<Reply> reply_writer_;
  protocol::Writer<protocol::WorkerNotice> notice_writer_;
  protocol::WaitSet waitset_;

  std::map<std::int64_t, std::unique_ptr<Experiment>> experiments_;
  std::map<std::int64_t, std::string> not_resumable_;  // experiment id -> why
  std::map<std::string, WorkerLink> workers_;
  WorkerRoster roster_;  // who owns each worker id (judges every WorkerStatus)
  Clock::time_point last_liveness_check_ = Clock::now();
  int testing_job_writer_failures_ = 0;
  std::unique_ptr<storage::ResultStore> waiting_store_;         // serve_while_waiting's, read-only
  std::vector<protocol::Received<Request>> deferred_requests_;  // left by serve_while_waiting
  std::map<std::string, Reply> replies_by_request_;
  std::deque<std::string> reply_order_;
  RefusalLog refusals_;
  std::int64_t malformed_ = 0;
  std::int64_t stale_ = 0;
};

}  // namespace

void run_coordinator(const CoordinatorOptions& options, const std::atomic<bool>& stop) {
  Coordinator coordinator(options, stop);
  coordinator.run();
}

}  // namespace bikeofc::coordinator
