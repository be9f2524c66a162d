#include "bikeofc/worker/worker_service.hpp"

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "bikeofc/core/batched_trials.hpp"
#include "bikeofc/core/build_info.hpp"
#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/trial.hpp"
#include "bikeofc/core/trial_summary.hpp"
#include "bikeofc/protocol/endpoints.hpp"
#include "bikeofc/protocol/process_identity.hpp"
#include "bikeofc/protocol/service_log.hpp"
#include "bikeofc/protocol/well_formed_samples.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/worker/prepared_point_cache.hpp"

namespace bikeofc::worker {
namespace {

using protocol::JobAssignment;
using protocol::JobResult;

constexpr std::string_view kLogComponent = "worker";  // its log records' and drops' name

void log(const std::string& text) { protocol::log_line(kLogComponent, text); }

// Trials per call of core::run_trials: a multiple of every lane width, and a batch of at most
// some tens of milliseconds, so that an abandoned job stops promptly.
constexpr std::int64_t trials_per_batch = 32;

std::string job_name(const JobAssignment& job) {
  return "experiment " + std::to_string(job.experiment_id) + " point " + std::to_string(job.point) +
         " " + protocol::to_string(job.work);
}

/// One slot: the job waiting for it and the thread that runs its jobs.
struct Slot {
  std::mutex mutex;
  std::condition_variable wake;
  std::optional<JobAssignment> pending;
  // The job being run or last run, to ignore a duplicate delivery of the same assignment.
  std::string current_coordinator;
  std::uint64_t current_assignment = 0;
  std::atomic<bool> preempt{false};
  // Progress of the running job, read by the DDS thread for WorkerStatus (0: idle).
  std::atomic<std::uint64_t> running_assignment{0};
  std::atomic<std::int32_t> trials_done{0};
};

class Worker {
 public:
  Worker(const WorkerOptions& options, const std::atomic<bool>& stop)
      : options_(options),
        stop_(stop),
        worker_id_(protocol::host_name() + "-" + std::to_string(getpid()) + "-" +
                   protocol::random_hex(8)),
        worker_name_(protocol::process_name()),
        core_version_(options.core_version_override.empty() ? core::core_version()
                                                            : options.core_version_override),
        participant_(options.deployment),
        status_writer_(participant_),
        result_writer_(participant_),
        job_reader_(participant_, protocol::partition_for_worker(worker_id_)),
        notice_reader_(participant_),
        waitset_(participant_),
        slots_(static_cast<std::size_t>(options.threads)) {
    waitset_.attach_reader(job_reader_.handle());
    waitset_.attach_reader(notice_reader_.handle());
  }

  WorkerSummary run() {
    log(worker_name_ + " (id " + worker_id_ + ") starting: " + std::to_string(options_.threads) +
        " threads, " + options_.deployment.describe() + ", core " + core_version_ + " [" +
        core::build_flags() + "]");
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      threads.emplace_back([this, i] {
        // Named so that an operator (or a test) can tell the slot threads from DDS's own.
        pthread_setname_np(pthread_self(),
                           ("bikeofc-slot-" + std::to_string(i)).substr(0, 15).c_str());
        run_slot(i);
      });
    }
    announce(protocol::WorkerState::ready);
    auto last_announce = std::chrono::steady_clock::now();
    auto last_heartbeat = last_announce;
    std::vector<protocol::SlotProgress> announced_progress;
    while (!stop_.load()) {
      try {
        waitset_.wait(DDS_MSECS(100));
        take_jobs();
        take_notices();
        // Progress feeds the coordinator's job deadlines: republish it about every second
        // while it changes. A slot that stopped progressing shows the same numbers again,
        // which is how a hung slot is told from a slow one. Unchanged, the status is
        // republished as a heartbeat, so that a coordinator that lost or refused this
        // worker's record (it could not create a job writer, say) admits it again.
        const auto now = std::chrono::steady_clock::now();
        if (now - last_announce >= progress_interval) {
          auto progress = slot_progress();
          if (progress != announced_progress || now - last_heartbeat >= heartbeat_interval) {
            announce(protocol::WorkerState::ready, progress);
            announced_progress = std::move(progress);
            last_heartbeat = now;
          }
          last_announce = now;
        }
      } catch (const std::exception& error) {
        log(std::string("error (continuing): ") + error.what());
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    for (Slot& slot : slots_) {
      std::lock_guard lock(slot.mutex);
      slot.wake.notify_all();
    }
    for (std::thread& thread : threads) thread.join();
    try {
      announce(protocol::WorkerState::stopping);
    } catch (const std::exception&) {
      // Leaving anyway; the coordinator notices the participant going away.
    }
    WorkerSummary summary;
    summary.trials_executed = trials_executed_.load();
    summary.jobs_done = jobs_done_.load();
    summary.jobs_failed = jobs_failed_.load();
    summary.malformed_messages = malformed_.count();
    log("stopping: executed " + std::to_string(summary.trials_executed) + " trials in " +
        std::to_string(summary.jobs_done) + " jobs (" + std::to_string(summary.jobs_failed) +
        " failed), " + std::to_string(summary.malformed_messages) + " malformed messages");
    return summary;
  }

 private:
  static constexpr auto progress_interval = std::chrono::milliseconds(1000);
  static constexpr auto heartbeat_interval = std::chrono::milliseconds(3000);

  std::vector<protocol::SlotProgress> slot_progress() const {
    std::vector<protocol::SlotProgress> progress;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      const std::uint64_t assignment = slots_[i].running_assignment.load();
      if (assignment == 0) continue;
      progress.push_back({static_cast<std::int32_t>(i), assignment, slots_[i].trials_done.load()});
    }
    return progress;
  }

  void announce(protocol::WorkerState state, std::vector<protocol::SlotProgress> progress = {}) {
    protocol::WorkerStatus status;
    status.progress = std::move(progress);
    status.worker_id = worker_id_;
    status.worker_name = worker_name_;
    status.core_version = core_version_;
    status.build_flags = core::build_flags();
    status.slots = static_cast<std::int32_t>(slots_.size());
    status.state = state;
    status.trials_executed = trials_executed_.load();
    status_writer_.write(status);
  }

  void take_jobs() {
    protocol::take_well_formed(job_reader_, "job assignment", malformed_, [&](auto& received) {
      if (!received.message) return;  // instance state change: the coordinator went away
      JobAssignment& job = *received.message;
      if (job.worker_id != worker_id_ || job.slot < 0 ||
          static_cast<std::size_t>(job.slot) >= slots_.size()) {
        malformed_.drop("dropped a job for worker " + job.worker_id + " slot " +
                        std::to_string(job.slot));
        return;
      }
      Slot& slot = slots_[static_cast<std::size_t>(job.slot)];
      std::lock_guard lock(slot.mutex);
      if (job.coordinator_id == slot.current_coordinator &&
          job.assignment_id == slot.current_assignment) {
        return;  // a duplicate of the job running or just run
      }
      if (!slot.current_coordinator.empty() && job.coordinator_id != slot.current_coordinator) {
        slot.preempt = true;
      }
      slot.pending = std::move(job);
      slot.wake.notify_all();
    });
  }

  void take_notices() {
    protocol::take_well_formed(notice_reader_, "notice", malformed_, [&](const auto& received) {
      if (!received.message || received.message->worker_id != worker_id_) return;
      const auto& notice = *received.message;
      if (rejected_by_.insert(notice.coordinator_id).second) {
        log("rejected by coordinator " + notice.coordinator_id + ": " + notice.message +
            "; this worker gets no work from it");
      }
    });
  }

  void run_slot(std::size_t index) {
    Slot& slot = slots_[index];
    for (;;) {
      JobAssignment job;
      {
        std::unique_lock lock(slot.mutex);
        slot.wake.wait(lock, [&] { return stop_.load() || slot.pending.has_value(); });
        if (stop_.load()) return;
        job = std::move(*slot.pending);
        slot.pending.reset();
        slot.current_coordinator = job.coordinator_id;
        slot.current_assignment = job.assignment_id;
        slot.preempt = false;
        slot.trials_done = 0;
        slot.running_assignment = job.assignment_id;
      }
      run_job(job, slot);
      slot.running_assignment = 0;
    }
  }

  void run_job(const JobAssignment& job, Slot& slot) {
    JobResult result;
    result.worker_id = worker_id_;
    result.worker_name = worker_name_;
    result.coordinator_id = job.coordinator_id;
    result.assignment_id = job.assignment_id;
    result.nonce = job.nonce;
    result.slot = job.slot;
    result.experiment_id = job.experiment_id;
    result.point = job.point;
    result.work = job.work;
    result.core_version = core_version_;
    result.build_flags = core::build_flags();
    result.ok = true;
    try {
      const auto* range = std::get_if<protocol::TrialRange>(&job.work);
      if (range == nullptr) {
        run_stability(job, result);
        send(result);
        return;
      }
      const auto point = cache_.get(job.point_json);
      auto& trials = result.outcome.emplace<std::vector<protocol::TrialOutcome>>();
      trials.reserve(static_cast<std::size_t>(range->count));
      // The trials run in batches side by side in SIMD lanes (core::run_trials, the same
      // results bit for bit); between batches the job can be abandoned. A slowed-down worker
      // (trial_sleep_us, for tests) runs one trial per batch, so that it stops as promptly as
      // before.
      const std::int64_t batch = options_.trial_sleep_us > 0 ? 1 : trials_per_batch;
      std::vector<core::TrialKey> keys;
      std::vector<core::TrialResult> results;
      for (std::int64_t first = range->first_trial; first < range->first_trial + range->count;
           first += batch) {
        if (stop_.load() || slot.preempt.load()) {
          log("abandoned " + job_name(job) +
              (stop_.load() ? " (stopping)" : " (coordinator changed)"));
          return;
        }
        if (job.point == options_.fail_point) {
          throw std::runtime_error("testing failure (BIKEOFC_TESTING_FAIL_POINT=" +
                                   std::to_string(options_.fail_point) + ")");
        }
        const std::int64_t count = std::min(batch, range->first_trial + range->count - first);
        keys.clear();
        for (std::int64_t trial = first; trial < first + count; ++trial) {
          keys.push_back(core::TrialKey{job.seed, static_cast<std::uint64_t>(job.point),
                                        static_cast<std::uint64_t>(trial)});
        }
        results.resize(keys.size());
        const auto start = std::chrono::steady_clock::now();
        core::run_trials(*point, keys, results);
        if (options_.trial_sleep_us > 0) {
          std::this_thread::sleep_for(std::chrono::microseconds(options_.trial_sleep_us * count));
        }
        // Each trial of a batch is charged an equal share of the batch's time.
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
            static_cast<double>(count);
        for (std::int64_t i = 0; i < count; ++i) {
          protocol::TrialOutcome outcome;
          outcome.trial = first + i;
          outcome.result = results[static_cast<std::size_t>(i)];
          outcome.run_seconds = seconds;
          trials.push_back(outcome);
        }
        trials_executed_ += count;
        slot.trials_done += static_cast<std::int32_t>(count);
      }
      if (range->summarize) result.outcome = summary_blocks(range->first_trial, trials);
      ++jobs_done_;
    } catch (const std::exception& error) {
      result.ok = false;
      result.error = error.what();
      result.outcome = {};  // no trials
      ++jobs_failed_;
      log("job failed, " + job_name(job) + ": " + result.error);
    }
    send(result);
  }

  // A "store": "summary" job's trials as its blocks (core/trial_summary.hpp): what is sent
  // instead of the trials.
  static std::vector<core::TrialBlockSummary> summary_blocks(
      std::int64_t first_trial, const std::vector<protocol::TrialOutcome>& trials) {
    std::vector<core::TrialResult> results;
    std::vector<double> run_seconds;
    results.reserve(trials.size());
    run_seconds.reserve(trials.size());
    for (const protocol::TrialOutcome& trial : trials) {
      results.push_back(trial.result);
      run_seconds.push_back(trial.run_seconds);
    }
    return core::summarize_trials(first_trial, results, run_seconds);
  }

  // A stability job: the linear analysis of its one point (no trials, no controller cache:
  // each point is analysed once). Throws like a trial job.
  void run_stability(const JobAssignment& job, JobResult& result) {
    if (job.point == options_.fail_point) {
      throw std::runtime_error("testing failure (BIKEOFC_TESTING_FAIL_POINT=" +
                               std::to_string(options_.fail_point) + ")");
    }
    const auto start = std::chrono::steady_clock::now();
    protocol::StabilityOutcome outcome;
    outcome.stability =
        core::point_stability(spec::point_from_json(nlohmann::json::parse(job.point_json)));
    if (options_.trial_sleep_us > 0)  // slowed down for tests, as a trial is
      std::this_thread::sleep_for(std::chrono::microseconds(options_.trial_sleep_us));
    outcome.run_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.outcome = outcome;
    ++jobs_done_;  // an analysis, not a trial: trials_executed_ stays
  }

  // A reliable keep-all write blocks (up to 1 s) while the coordinator's reader is full;
  // keep trying until stopped: the result is the job's only output.
  void send(const JobResult& result) {
    for (;;) {
      try {
        result_writer_.write(result);
        return;
      } catch (const protocol::DdsError& error) {
        if (stop_.load()) return;
        log(std::string("result write failed, retrying: ") + error.what());
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
  }

  const WorkerOptions options_;
  const std::atomic<bool>& stop_;
  const std::string worker_id_;
  const std::string worker_name_;
  const std::string core_version_;
  protocol::Participant participant_;
  protocol::Writer<protocol::WorkerStatus> status_writer_;
  protocol::Writer<protocol::JobResult> result_writer_;
  protocol::Reader<protocol::JobAssignment> job_reader_;
  protocol::Reader<protocol::WorkerNotice> notice_reader_;
  protocol::WaitSet waitset_;
  std::vector<Slot> slots_;
  PreparedPointCache cache_;
  std::atomic<std::int64_t> trials_executed_{0};
  std::atomic<std::int64_t> jobs_done_{0};
  std::atomic<std::int64_t> jobs_failed_{0};
  protocol::DroppedSamples malformed_{kLogComponent};
  std::set<std::string> rejected_by_;
};

}  // namespace

WorkerSummary run_worker(const WorkerOptions& options, const std::atomic<bool>& stop) {
  if (options.threads < 1) throw std::invalid_argument("threads must be >= 1");
  Worker worker(options, stop);
  return worker.run();
}

}  // namespace bikeofc::worker
