#include "bikeofc/coordinator/coordinator_service.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "bikeofc/coordinator/job_plan.hpp"
#include "bikeofc/core/build_info.hpp"
#include "bikeofc/protocol/endpoints.hpp"
#include "bikeofc/protocol/process_identity.hpp"
#include "bikeofc/protocol/service_log.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::coordinator {
namespace {

using Clock = std::chrono::steady_clock;
using protocol::JobAssignment;
using protocol::JobResult;
using protocol::Reply;
using protocol::ReplyStatus;
using protocol::Request;
using protocol::RequestKind;
using protocol::WorkerStatus;

void log(const std::string& text) { protocol::log_line("coordinator", text); }

std::int64_t trials_in(const std::vector<Job>& jobs) {
  std::int64_t trials = 0;
  for (const Job& job : jobs) trials += job.count;
  return trials;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// A job waiting for a worker, with its failure history.
struct PendingJob {
  Job job;
  int attempts = 0;                   // failed attempts so far
  std::set<std::string> failed_on;    // worker ids
  std::string last_error;
};

struct Assignment {
  PendingJob pending;
  std::string worker_id;
  std::int32_t slot = 0;
  Clock::time_point sent;
};

struct Experiment {
  std::int64_t id = 0;
  spec::ExperimentSpec spec;
  std::int64_t trials_total = 0;
  std::int64_t trials_done = 0;    // stored, or received and waiting to be stored
  std::int64_t trials_failed = 0;
  std::int64_t queued_jobs = 0;
  std::int64_t outstanding_jobs = 0;
  bool started = false;            // status set to "running"
  bool cancelled = false;
  Clock::time_point since = Clock::now();
  std::deque<std::pair<Clock::time_point, std::int64_t>> progress;  // (time, trials_done)
  // The JSON of the last point shipped: consecutive jobs are mostly of the same point.
  std::int64_t cached_point = -1;
  std::string cached_point_json;

  const std::string& point_json(std::int64_t point) {
    if (point != cached_point) {
      cached_point_json = spec::point_to_json(spec.point(point).point).dump();
      cached_point = point;
    }
    return cached_point_json;
  }
  double rate() const {  // trials per second over the last ~10 s
    if (progress.size() < 2) return 0.0;
    const double dt = std::chrono::duration<double>(progress.back().first - progress.front().first).count();
    return dt > 0 ? static_cast<double>(progress.back().second - progress.front().second) / dt : 0.0;
  }
};

struct Worker {
  WorkerStatus status;
  bool accepted = false;
  bool matched = false;  // its job reader matched our writer in its partition
  std::unique_ptr<protocol::Writer<JobAssignment>> job_writer;
  std::vector<std::optional<std::uint64_t>> slots;  // the assignment each slot is running
};

class Coordinator {
 public:
  explicit Coordinator(const CoordinatorOptions& options, const std::atomic<bool>& stop)
      : options_(options),
        stop_(stop),
        coordinator_id_("coordinator-" + protocol::host_name() + "-" + std::to_string(getpid()) + "-" +
                        protocol::random_hex(8)),
        core_version_(options.core_version_override.empty() ? core::core_version()
                                                            : options.core_version_override),
        store_(options.database_path),
        participant_(options.domain),
        status_reader_(participant_),
        result_reader_(participant_),
        request_reader_(participant_),
        reply_writer_(participant_),
        notice_writer_(participant_),
        waitset_(participant_) {
    waitset_.attach_reader(status_reader_.handle());
    waitset_.attach_reader(result_reader_.handle());
    waitset_.attach_reader(request_reader_.handle());
    limits_.max_trials_total = options.max_trials_total;
    // A file may hold at least one experiment as large as --max-trials allows (until the
    // coordinator has an option of its own for spec::SpecLimits::max_trials_per_submission).
    limits_.max_trials_per_submission = std::max(limits_.max_trials_per_submission, options.max_trials_total);
  }

  void run() {
    log(coordinator_id_ + " starting: database " + options_.database_path + ", domain " +
        std::to_string(options_.domain) + ", core " + core_version_ + " [" + core::build_flags() + "]");
    resume_unfinished();
    auto last_progress_log = Clock::now();
    while (!stop_.load()) {
      try {
        waitset_.wait(DDS_MSECS(20));
        take_worker_statuses();
        take_results();
        take_requests();
        assign_jobs();
        const std::size_t unstored = rows_.size() + stability_rows_.size();
        if (unstored > 0 && (unstored >= options_.flush_rows || seconds_since(first_row_at_) >= options_.flush_seconds)) {
          flush();
        }
        finish_experiments();
        record_progress();
        if (seconds_since(last_progress_log) >= options_.progress_log_seconds) {
          log_progress();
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
    log("stopping: " + std::to_string(malformed_) + " malformed and " + std::to_string(stale_) +
        " stale messages dropped; unfinished experiments resume at the next start");
  }

 private:
  // ---- experiments ------------------------------------------------------------------

  void resume_unfinished() {
    for (const storage::ExperimentRow& row : store_.experiments()) {
      if (row.status != "queued" && row.status != "running") continue;
      try {
        spec::SpecLimits generous;  // a stored spec was accepted once; do not refuse it now
        generous.max_trials_total = std::numeric_limits<std::int64_t>::max();
        generous.max_points = std::numeric_limits<std::int64_t>::max();
        spec::ExperimentSpec experiment = spec::parse_experiment(nlohmann::json::parse(row.spec_json), generous);
        const auto stored = store_.stored_trial_keys(row.id);
        const auto jobs = plan_jobs(experiment, row.id, stored);
        log("resuming experiment " + std::to_string(row.id) + " (" + row.name + "): " +
            std::to_string(stored.size()) + " of " + std::to_string(experiment.trials_total()) +
            " trials stored, " + std::to_string(trials_in(jobs)) + " trials in " + std::to_string(jobs.size()) +
            " jobs to run");
        add_experiment(row.id, std::move(experiment), static_cast<std::int64_t>(stored.size()), jobs);
      } catch (const std::exception& error) {
        log("cannot resume experiment " + std::to_string(row.id) + ": " + error.what() + "; marking it failed");
        store_.set_status(row.id, "failed");
      }
    }
  }

  void add_experiment(std::int64_t id, spec::ExperimentSpec spec, std::int64_t trials_stored,
                      const std::vector<Job>& jobs) {
    auto experiment = std::make_unique<Experiment>();
    experiment->id = id;
    experiment->trials_total = spec.trials_total();
    experiment->trials_done = trials_stored;
    experiment->spec = std::move(spec);
    experiment->queued_jobs = static_cast<std::int64_t>(jobs.size());
    for (const Job& job : jobs) queue_.push_back(PendingJob{job, 0, {}, {}});
    experiments_[id] = std::move(experiment);
  }

  /// An experiment with nothing queued or outstanding is finished once its rows are stored.
  void finish_experiments() {
    for (auto it = experiments_.begin(); it != experiments_.end();) {
      Experiment& experiment = *it->second;
      if (experiment.queued_jobs > 0 || experiment.outstanding_jobs > 0 || experiment.cancelled) {
        ++it;
        continue;
      }
      if (!rows_.empty() || !stability_rows_.empty()) flush();
      if (!rows_.empty() || !stability_rows_.empty()) return;  // the store failed; try again later
      const std::string status = experiment.trials_failed > 0 ? "failed" : "done";
      try {
        store_.set_status(experiment.id, status);
      } catch (const std::exception& error) {
        log("cannot set the status of experiment " + std::to_string(experiment.id) + ": " + error.what());
        return;
      }
      log("experiment " + std::to_string(experiment.id) + " (" + experiment.spec.name + ") " + status + ": " +
          std::to_string(experiment.trials_done) + " trials stored, " + std::to_string(experiment.trials_failed) +
          " failed, " + std::to_string(static_cast<long long>(seconds_since(experiment.since) * 1000)) + " ms");
      it = experiments_.erase(it);
    }
  }

  void record_progress() {
    const auto now = Clock::now();
    for (auto& [id, experiment] : experiments_) {
      auto& progress = experiment->progress;
      if (!progress.empty() && now - progress.back().first < std::chrono::milliseconds(250)) continue;
      progress.emplace_back(now, experiment->trials_done);
      while (progress.size() > 2 && now - progress.front().first > std::chrono::seconds(10)) progress.pop_front();
    }
  }

  void log_progress() {
    for (const auto& [id, experiment] : experiments_) {
      log("experiment " + std::to_string(id) + ": " + std::to_string(experiment->trials_done) + "/" +
          std::to_string(experiment->trials_total) + " trials, " +
          std::to_string(static_cast<long long>(experiment->rate())) + "/s, " +
          std::to_string(workers_accepted()) + " workers");
    }
  }

  std::size_t workers_accepted() const {
    return static_cast<std::size_t>(std::count_if(workers_.begin(), workers_.end(),
                                                  [](const auto& entry) { return entry.second.accepted; }));
  }

  // ---- workers ----------------------------------------------------------------------

  void take_worker_statuses() {
    for (auto& received : status_reader_.take()) {
      if (!received.malformed.empty()) {
        ++malformed_;
        log("dropped a malformed worker status: " + received.malformed);
        continue;
      }
      if (received.message) {
        const WorkerStatus& status = *received.message;
        instances_[received.instance] = status.worker_id;
        if (status.state == protocol::WorkerState::stopping) {
          worker_gone(status.worker_id, "is stopping");
          continue;
        }
        worker_seen(status);
      }
      if (!received.alive) {
        if (auto it = instances_.find(received.instance); it != instances_.end()) {
          worker_gone(it->second, "is gone (left, or its lease expired)");
          instances_.erase(it);
        }
      }
    }
  }

  void worker_seen(const WorkerStatus& status) {
    auto [it, is_new] = workers_.try_emplace(status.worker_id);
    Worker& worker = it->second;
    worker.status = status;
    if (!is_new) {
      if (worker.accepted && static_cast<std::size_t>(status.slots) > worker.slots.size()) {
        worker.slots.resize(static_cast<std::size_t>(status.slots));
      }
      return;
    }
    if (status.core_version != core_version_) {
      const std::string message = "core version " + status.core_version + " differs from the coordinator's " +
                                  core_version_ + "; results of different core versions are never mixed";
      log("rejecting worker " + status.worker_name + " (" + status.worker_id + "): " + message);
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
      log("note: worker " + status.worker_name + " was built with [" + status.build_flags + "], the coordinator with [" +
          core::build_flags() + "]");
    }
    worker.accepted = true;
    worker.job_writer = std::make_unique<protocol::Writer<JobAssignment>>(
        participant_, protocol::partition_for_worker(status.worker_id));
    worker.slots.assign(static_cast<std::size_t>(status.slots), std::nullopt);
    log("worker " + status.worker_name + " (" + status.worker_id + ") joined with " + std::to_string(status.slots) +
        " slots");
  }

  void worker_gone(const std::string& worker_id, const std::string& why) {
    auto it = workers_.find(worker_id);
    if (it == workers_.end()) return;
    std::int64_t requeued = 0;
    for (auto& slot : it->second.slots) {
      if (!slot) continue;
      if (auto assignment = assignments_.find(*slot); assignment != assignments_.end()) {
        Experiment* experiment = find_experiment(assignment->second.pending.job.experiment_id);
        if (experiment) {
          --experiment->outstanding_jobs;
          if (!experiment->cancelled) {
            ++experiment->queued_jobs;
            queue_.push_front(assignment->second.pending);
            ++requeued;
          }
        }
        assignments_.erase(assignment);
      }
    }
    log("worker " + it->second.status.worker_name + " (" + worker_id + ") " + why + "; " + std::to_string(requeued) +
        " unfinished jobs re-queued");
    workers_.erase(it);  // deleting its job writer also drops the worker's job instances
  }

  // ---- assignment -------------------------------------------------------------------

  /// The queue position of a job for `worker_id`: the first job that has not failed on it,
  /// else the first that has failed on every accepted worker (then any worker will do).
  std::deque<PendingJob>::iterator choose_job(const std::string& worker_id) {
    for (auto it = queue_.begin(); it != queue_.end(); ++it) {
      if (!it->failed_on.contains(worker_id)) return it;
      const bool failed_everywhere = std::all_of(workers_.begin(), workers_.end(), [&](const auto& entry) {
        return !entry.second.accepted || it->failed_on.contains(entry.first);
      });
      if (failed_everywhere) return it;
    }
    return queue_.end();
  }

  void assign_jobs() {
    if (queue_.empty()) return;
    for (auto& [worker_id, worker] : workers_) {
      if (!worker.accepted) continue;
      if (!worker.matched) {
        worker.matched = worker.job_writer->matched_readers() > 0;
        if (!worker.matched) continue;
      }
      for (std::size_t slot = 0; slot < worker.slots.size() && !queue_.empty(); ++slot) {
        if (worker.slots[slot]) continue;
        auto chosen = choose_job(worker_id);
        if (chosen == queue_.end()) break;
        PendingJob pending = std::move(*chosen);
        queue_.erase(chosen);
        Experiment* experiment = find_experiment(pending.job.experiment_id);
        if (!experiment || experiment->cancelled) continue;
        --experiment->queued_jobs;
        JobAssignment message;
        message.worker_id = worker_id;
        message.slot = static_cast<std::int32_t>(slot);
        message.coordinator_id = coordinator_id_;
        message.assignment_id = ++last_assignment_id_;
        message.experiment_id = pending.job.experiment_id;
        message.point = pending.job.point;
        message.seed = experiment->spec.seed;
        message.first_trial = pending.job.first_trial;
        message.count = pending.job.count;
        message.point_json = experiment->point_json(pending.job.point);
        message.kind = experiment->spec.kind == spec::ExperimentKind::stability ? protocol::JobKind::stability
                                                                                : protocol::JobKind::trials;
        try {
          worker.job_writer->write(message);
        } catch (const std::exception& error) {
          log("cannot send a job to " + worker.status.worker_name + ": " + error.what());
          ++experiment->queued_jobs;
          queue_.push_front(std::move(pending));
          break;
        }
        ++experiment->outstanding_jobs;
        worker.slots[slot] = message.assignment_id;
        assignments_[message.assignment_id] =
            Assignment{std::move(pending), worker_id, message.slot, Clock::now()};
        if (!experiment->started) {
          experiment->started = true;
          try {
            store_.set_status(experiment->id, "running");
          } catch (const std::exception& error) {
            log(std::string("cannot mark the experiment running: ") + error.what());
          }
        }
      }
    }
  }

  Experiment* find_experiment(std::int64_t id) {
    auto it = experiments_.find(id);
    return it == experiments_.end() ? nullptr : it->second.get();
  }

  // ---- results ----------------------------------------------------------------------

  void take_results() {
    for (auto& received : result_reader_.take()) {
      if (!received.malformed.empty()) {
        ++malformed_;
        log("dropped a malformed job result: " + received.malformed);
        continue;
      }
      if (received.message) handle_result(*received.message);
    }
  }

  void handle_result(const JobResult& result) {
    auto it = assignments_.find(result.assignment_id);
    if (result.coordinator_id != coordinator_id_ || it == assignments_.end()) {
      ++stale_;  // for an earlier coordinator, or re-offered after its worker was lost
      return;
    }
    Assignment& assignment = it->second;
    const Job job = assignment.pending.job;  // a copy: the assignment is erased below
    if (result.worker_id != assignment.worker_id || result.experiment_id != job.experiment_id ||
        result.point != job.point || result.first_trial != job.first_trial || result.count != job.count) {
      ++malformed_;
      log("dropped a job result that does not match its assignment " + std::to_string(result.assignment_id));
      return;
    }
    PendingJob pending = std::move(assignment.pending);
    if (auto worker = workers_.find(assignment.worker_id); worker != workers_.end()) {
      auto& slots = worker->second.slots;
      if (static_cast<std::size_t>(assignment.slot) < slots.size()) slots[static_cast<std::size_t>(assignment.slot)].reset();
    }
    assignments_.erase(it);
    Experiment* experiment = find_experiment(job.experiment_id);
    if (!experiment) return;
    --experiment->outstanding_jobs;
    if (experiment->cancelled) return;

    std::string error = result.ok ? "" : result.error;
    if (result.ok && result.core_version != core_version_) {
      error = "result computed by core " + result.core_version + ", coordinator has " + core_version_;
    }
    const bool stability = experiment->spec.kind == spec::ExperimentKind::stability;
    if (error.empty() && stability != !result.stability.empty()) {
      error = stability ? "trial results for a stability job" : "stability results for a trial job";
    }
    if (error.empty() && stability) {
      if (rows_.empty() && stability_rows_.empty()) first_row_at_ = Clock::now();
      for (const protocol::StabilityOutcome& outcome : result.stability) {
        stability_rows_.push_back({job.experiment_id, job.point, outcome.stability, result.worker_name,
                                   outcome.run_seconds, result.core_version, result.build_flags});
      }
      experiment->trials_done += job.count;
      return;
    }
    if (error.empty()) {
      if (rows_.empty() && stability_rows_.empty()) first_row_at_ = Clock::now();
      for (const protocol::TrialOutcome& outcome : result.trials) {
        storage::StoredTrial row;
        row.experiment_id = job.experiment_id;
        row.point = job.point;
        row.trial = outcome.trial;
        row.seed = experiment->spec.seed;
        row.result = outcome.result;
        row.worker = result.worker_name;
        row.run_seconds = outcome.run_seconds;
        row.core_version = result.core_version;
        row.build_flags = result.build_flags;
        rows_.push_back(std::move(row));
      }
      experiment->trials_done += job.count;
      return;
    }
    ++pending.attempts;
    pending.failed_on.insert(result.worker_id);
    pending.last_error = error;
    const std::string where = "experiment " + std::to_string(job.experiment_id) + " point " +
                              std::to_string(job.point) + " trials " + std::to_string(job.first_trial) + "+" +
                              std::to_string(job.count);
    if (pending.attempts < options_.max_attempts) {
      log("job failed on " + result.worker_name + " (attempt " + std::to_string(pending.attempts) + " of " +
          std::to_string(options_.max_attempts) + "), " + where + ": " + error + "; retrying");
      ++experiment->queued_jobs;
      queue_.push_front(std::move(pending));
      return;
    }
    log("job failed for good after " + std::to_string(pending.attempts) + " attempts, " + where + ": " + error);
    try {
      store_.record_failed_job(job.experiment_id, job.point, job.first_trial, job.count, error);
    } catch (const std::exception& store_error) {
      log(std::string("cannot record the failed job: ") + store_error.what());
    }
    experiment->trials_failed += job.count;
  }

  void flush() {
    try {
      if (!rows_.empty()) {
        store_.insert_trials(rows_);
        rows_.clear();
      }
      if (!stability_rows_.empty()) {
        store_.insert_stability(stability_rows_);
        stability_rows_.clear();
      }
    } catch (const std::exception& error) {
      log(std::string("storing results failed, will retry: ") + error.what());
    }
  }

  // ---- requests ---------------------------------------------------------------------

  void take_requests() {
    for (auto& received : request_reader_.take()) {
      if (!received.malformed.empty()) {
        ++malformed_;
        log("dropped a malformed request: " + received.malformed);
        continue;
      }
      if (!received.message) continue;
      const Request& request = *received.message;
      // A client repeats a request it got no reply to: answer it again, do not redo it.
      if (auto done = replies_by_request_.find(request.request_id); done != replies_by_request_.end()) {
        send_reply(done->second);
        continue;
      }
      Reply reply;
      reply.request_id = request.request_id;
      reply.coordinator_id = coordinator_id_;
      try {
        switch (request.kind) {
          case RequestKind::submit: reply.text = submit(request); break;
          case RequestKind::cancel: reply.text = cancel(request.experiment_id); break;
          case RequestKind::status: reply.text = status(request.experiment_id); break;
        }
      } catch (const std::invalid_argument& error) {  // SpecInvalid and bad arguments
        reply.status = ReplyStatus::invalid;
        reply.message = error.what();
      } catch (const std::exception& error) {
        reply.status = ReplyStatus::error;
        reply.message = error.what();
      }
      if (request.kind != RequestKind::status) {
        log("request " + request.request_id + " from " + request.client + ": " +
            (reply.status == ReplyStatus::ok ? reply.text : reply.message));
        replies_by_request_[request.request_id] = reply;
        reply_order_.push_back(request.request_id);
        if (reply_order_.size() > 1024) {
          replies_by_request_.erase(reply_order_.front());
          reply_order_.pop_front();
        }
      }
      send_reply(reply);
    }
  }

  void send_reply(const Reply& reply) {
    try {
      reply_writer_.write(reply);
    } catch (const std::exception& error) {
      log(std::string("cannot send a reply: ") + error.what());
    }
  }

  std::string submit(const Request& request) {
    // Validated again here: the client's check is a courtesy, the network is not trusted.
    std::vector<spec::ExperimentSpec> experiments = spec::parse_spec_text(request.text, limits_);
    nlohmann::json ids = nlohmann::json::array();
    for (spec::ExperimentSpec& experiment : experiments) {
      const std::int64_t id = store_.create_experiment(experiment, core_version_);
      const auto jobs = plan_jobs(experiment, id);
      log("experiment " + std::to_string(id) + " (" + experiment.name + "): " +
          std::to_string(experiment.point_count()) + " points x " + std::to_string(experiment.trials_per_point) +
          " trials, " + std::to_string(jobs.size()) + " jobs of up to " + std::to_string(job_size_for(experiment)) +
          " trials");
      add_experiment(id, std::move(experiment), 0, jobs);
      ids.push_back(id);
    }
    return nlohmann::json{{"experiments", ids}}.dump();
  }

  std::string cancel(std::int64_t id) {
    Experiment* experiment = find_experiment(id);
    if (!experiment) {
      const auto row = store_.experiment(id);
      if (!row) throw std::invalid_argument("no experiment " + std::to_string(id));
      throw std::invalid_argument("experiment " + std::to_string(id) + " is " + row->status + ", not running");
    }
    experiment->cancelled = true;
    std::erase_if(queue_, [&](const PendingJob& pending) { return pending.job.experiment_id == id; });
    experiment->queued_jobs = 0;
    flush();
    store_.set_status(id, "cancelled");
    const std::int64_t done = experiment->trials_done;
    // Outstanding jobs finish on their workers; their results are dropped on arrival.
    // The slots stay busy until then, so the record stays until its last result.
    experiments_.erase(id);
    return nlohmann::json{{"cancelled", id}, {"trials_done", done}}.dump();
  }

  std::string status(std::int64_t id) {
    nlohmann::json list = nlohmann::json::array();
    for (const storage::ExperimentRow& row : store_.experiments()) {
      if (id != 0 && row.id != id) continue;
      nlohmann::json entry{{"id", row.id},           {"name", row.name},
                           {"status", row.status},   {"trials_done", row.trials_done},
                           {"trials_total", row.trials_total}, {"trials_failed", row.trials_failed},
                           {"rate", 0.0},            {"created_at", row.created_at},
                           {"updated_at", row.updated_at}};
      if (const Experiment* live = find_experiment(row.id)) {
        entry["trials_done"] = live->trials_done;  // including results not yet stored
        entry["trials_failed"] = live->trials_failed;
        entry["rate"] = live->rate();
      }
      list.push_back(std::move(entry));
    }
    if (id != 0 && list.empty()) throw std::invalid_argument("no experiment " + std::to_string(id));
    return nlohmann::json{{"workers", workers_accepted()}, {"experiments", list}}.dump();
  }

  const CoordinatorOptions options_;
  const std::atomic<bool>& stop_;
  const std::string coordinator_id_;
  const std::string core_version_;
  spec::SpecLimits limits_;
  storage::ResultStore store_;
  protocol::Participant participant_;
  protocol::Reader<WorkerStatus> status_reader_;
  protocol::Reader<JobResult> result_reader_;
  protocol::Reader<Request> request_reader_;
  protocol::Writer<Reply> reply_writer_;
  protocol::Writer<protocol::WorkerNotice> notice_writer_;
  protocol::WaitSet waitset_;

  std::map<std::int64_t, std::unique_ptr<Experiment>> experiments_;
  std::deque<PendingJob> queue_;
  std::map<std::uint64_t, Assignment> assignments_;
  std::uint64_t last_assignment_id_ = 0;
  std::map<std::string, Worker> workers_;
  std::map<dds_instance_handle_t, std::string> instances_;  // WorkerStatus instance -> worker id
  std::vector<storage::StoredTrial> rows_;
  std::vector<storage::StoredStability> stability_rows_;
  Clock::time_point first_row_at_;
  std::map<std::string, Reply> replies_by_request_;
  std::deque<std::string> reply_order_;
  std::int64_t malformed_ = 0;
  std::int64_t stale_ = 0;
};

}  // namespace

void run_coordinator(const CoordinatorOptions& options, const std::atomic<bool>& stop) {
  Coordinator coordinator(options, stop);
  coordinator.run();
}

}  // namespace bikeofc::coordinator
