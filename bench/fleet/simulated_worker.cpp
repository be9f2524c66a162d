#include "simulated_worker.hpp"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <tuple>
#include <utility>

#include "bikeofc/core/batched_trials.hpp"
#include "bikeofc/core/build_info.hpp"
#include "bikeofc/core/trial_summary.hpp"
#include "bikeofc/protocol/endpoints.hpp"
#include "bikeofc/protocol/process_identity.hpp"
#include "bikeofc/worker/prepared_point_cache.hpp"

namespace bikeofc::bench {
namespace {

using Clock = std::chrono::system_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

struct SimulatedSlot {
  std::optional<protocol::JobAssignment> job;  // present while busy
  Clock::time_point started, due;
  Clock::time_point idle_since;
  std::optional<Clock::time_point> returned_at;  // when its last result was sent
};

class SimulatedWorker {
 public:
  explicit SimulatedWorker(const SimulatedWorkerOptions& options)
      : options_(options),
        worker_id_(protocol::host_name() + "-" + std::to_string(getpid()) + "-" +
                   protocol::random_hex(8)),
        worker_name_(protocol::host_name() + ":" + std::to_string(getpid()) + "/sim-" +
                     worker_id_.substr(worker_id_.size() - 4)),
        participant_(options.deployment),
        status_writer_(participant_),
        result_writer_(participant_),
        job_reader_(participant_, protocol::partition_for_worker(worker_id_)),
        notice_reader_(participant_),
        waitset_(participant_),
        slots_(static_cast<std::size_t>(options.slots)) {
    waitset_.attach_reader(job_reader_.handle());
    waitset_.attach_reader(notice_reader_.handle());
    const Clock::time_point now = Clock::now();
    for (SimulatedSlot& slot : slots_) slot.idle_since = now;
  }

  SlotStats run(const std::atomic<bool>& stop) {
    announce({});
    Clock::time_point last_announce = Clock::now();
    while (!stop.load()) {
      Clock::time_point now = Clock::now();
      auto wait = std::chrono::milliseconds(100);
      for (const SimulatedSlot& slot : slots_) {
        if (!slot.job) continue;
        const auto until = std::chrono::duration_cast<std::chrono::milliseconds>(slot.due - now);
        wait = std::clamp(until, std::chrono::milliseconds(0), wait);
      }
      waitset_.wait(DDS_MSECS(wait.count()));
      take_jobs();
      take_notices();
      now = Clock::now();
      for (SimulatedSlot& slot : slots_) {
        if (slot.job && slot.due <= now) finish(slot, now);
      }
      if (now - last_announce >= std::chrono::seconds(1)) {
        announce(progress(now));
        last_announce = now;
      }
    }
    const Clock::time_point now = Clock::now();
    for (SimulatedSlot& slot : slots_) {
      if (!slot.job) count_idle(slot.idle_since, now);
    }
    stats_.slot_seconds = static_cast<double>(slots_.size()) *
                          seconds_between(options_.window_start, options_.window_end);
    return stats_;
  }

 private:
  bool in_window(Clock::time_point t) const {
    return t >= options_.window_start && t < options_.window_end;
  }

  void count_idle(Clock::time_point from, Clock::time_point to) {
    from = std::max(from, options_.window_start);
    to = std::min(to, options_.window_end);
    if (to > from) stats_.idle_seconds += seconds_between(from, to);
  }

  std::vector<protocol::SlotProgress> progress(Clock::time_point now) const {
    std::vector<protocol::SlotProgress> busy;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      const SimulatedSlot& slot = slots_[i];
      if (!slot.job) continue;
      const auto& range = std::get<protocol::TrialRange>(slot.job->work);
      const auto done = static_cast<std::int32_t>(std::min<double>(
          range.count, seconds_between(slot.started, now) * options_.trials_per_second));
      busy.push_back({static_cast<std::int32_t>(i), slot.job->assignment_id, done});
    }
    return busy;
  }

  void announce(std::vector<protocol::SlotProgress> busy) {
    protocol::WorkerStatus status;
    status.worker_id = worker_id_;
    status.worker_name = worker_name_;
    status.core_version = core::core_version();
    status.build_flags = core::build_flags();
    status.slots = static_cast<std::int32_t>(slots_.size());
    status.state = protocol::WorkerState::ready;
    status.trials_executed = trials_executed_;
    status.progress = std::move(busy);
    status_writer_.write(status);
  }

  void take_jobs() {
    for (auto& received : job_reader_.take()) {
      if (!received.malformed.empty()) {
        ++stats_.malformed;
        continue;
      }
      if (!received.message) continue;
      protocol::JobAssignment& job = *received.message;
      if (job.worker_id != worker_id_ || job.slot < 0 ||
          static_cast<std::size_t>(job.slot) >= slots_.size() ||
          !std::holds_alternative<protocol::TrialRange>(job.work)) {
        ++stats_.malformed;
        continue;
      }
      SimulatedSlot& slot = slots_[static_cast<std::size_t>(job.slot)];
      if (slot.job && slot.job->assignment_id == job.assignment_id &&
          slot.job->coordinator_id == job.coordinator_id) {
        continue;  // a duplicate delivery of the job it runs
      }
      if (last_assignment_[job.slot] == job.assignment_id) continue;  // of the job it ran
      const Clock::time_point now = Clock::now();
      if (!slot.job) count_idle(slot.idle_since, now);
      if (slot.returned_at && in_window(now)) {
        stats_.assignment_latencies.push_back(seconds_between(*slot.returned_at, now));
      }
      replayed(job);  // computed now, outside the slot's simulated time
      const auto count = std::get<protocol::TrialRange>(job.work).count;
      slot.started = Clock::now();
      slot.due =
          slot.started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                             static_cast<double>(count) / options_.trials_per_second));
      last_assignment_[job.slot] = job.assignment_id;
      slot.job = std::move(job);
    }
  }

  void take_notices() {
    for (auto& received : notice_reader_.take()) {
      if (received.message && received.message->worker_id == worker_id_) {
        std::cerr << "fleet_bench: worker " << worker_id_
                  << " rejected: " << received.message->message << "\n";
      }
    }
  }

  // The job's trials as their blocks, as a real worker returns them for "store": "summary".
  // The replayed rows repeat every replayed_trials trials, so a job's blocks repeat with the
  // job's start modulo lcm(replayed_trials, block): summarised once per such start and
  // count (the bench's own CPU stays small beside the coordinator's), then moved to the
  // job's trials.
  std::vector<core::TrialBlockSummary> summary_blocks(const protocol::JobAssignment& job,
                                                      const protocol::TrialRange& range,
                                                      const std::vector<core::TrialResult>& rows) {
    const std::int64_t period =
        std::lcm(static_cast<std::int64_t>(rows.size()), core::kSummaryBlockTrials);
    const std::int64_t phase = range.first_trial % period;
    const auto key = std::make_tuple(job.experiment_id, job.point, phase, range.count);
    auto it = summaries_.find(key);
    if (it == summaries_.end()) {
      std::vector<core::TrialResult> results;
      results.reserve(static_cast<std::size_t>(range.count));
      for (std::int64_t trial = phase; trial < phase + range.count; ++trial)
        results.push_back(rows[static_cast<std::size_t>(trial) % rows.size()]);
      const std::vector<double> seconds(results.size(), 1.0 / options_.trials_per_second);
      it = summaries_.emplace(key, core::summarize_trials(phase, results, seconds)).first;
    }
    std::vector<core::TrialBlockSummary> blocks = it->second;
    for (auto& block : blocks) block.first_trial += range.first_trial - phase;
    return blocks;
  }

  // The point's replayed trials: its first replayed_trials trials, computed once per process
  // (its simulated workers share them, so a point costs its real trials once, not once per
  // worker that meets it).
  const std::vector<core::TrialResult>& replayed(const protocol::JobAssignment& job) {
    static std::mutex mutex;
    static std::map<std::pair<std::int64_t, std::int64_t>, std::vector<core::TrialResult>> shared;
    const auto key = std::make_pair(job.experiment_id, job.point);
    {
      std::lock_guard lock(mutex);
      auto it = shared.find(key);
      if (it != shared.end()) return it->second;  // std::map: its elements never move
    }
    const auto point = points_.get(job.point_json);
    std::vector<core::TrialKey> keys;
    for (int trial = 0; trial < options_.replayed_trials; ++trial) {
      keys.push_back(
          {job.seed, static_cast<std::uint64_t>(job.point), static_cast<std::uint64_t>(trial)});
    }
    std::vector<core::TrialResult> results(keys.size());
    core::run_trials(*point, keys, results);
    std::lock_guard lock(mutex);
    return shared.emplace(key, std::move(results)).first->second;  // or another thread's
  }

  void finish(SimulatedSlot& slot, Clock::time_point now) {
    const protocol::JobAssignment& job = *slot.job;
    const auto& range = std::get<protocol::TrialRange>(job.work);
    const std::vector<core::TrialResult>& rows = replayed(job);
    protocol::JobResult result;
    result.worker_id = worker_id_;
    result.worker_name = worker_name_;
    result.coordinator_id = job.coordinator_id;
    result.assignment_id = job.assignment_id;
    result.nonce = job.nonce;
    result.slot = job.slot;
    result.experiment_id = job.experiment_id;
    result.point = job.point;
    result.work = job.work;
    result.core_version = core::core_version();
    result.build_flags = core::build_flags();
    result.ok = true;
    if (range.summarize) {
      result.outcome = summary_blocks(job, range, rows);
    } else {
      auto& trials = result.outcome.emplace<std::vector<protocol::TrialOutcome>>();
      trials.reserve(static_cast<std::size_t>(range.count));
      for (std::int64_t trial = range.first_trial; trial < range.first_trial + range.count;
           ++trial) {
        trials.push_back({trial, rows[static_cast<std::size_t>(trial) % rows.size()],
                          1.0 / options_.trials_per_second});
      }
    }
    for (;;) {
      try {
        result_writer_.write(result);
        break;
      } catch (const protocol::DdsError&) {
        // The coordinator's reader is full (a reliable write blocks up to 1 s): as the real
        // worker does, try again; the slot stays busy meanwhile.
      }
    }
    now = Clock::now();
    trials_executed_ += range.count;
    if (in_window(now)) {
      ++stats_.jobs;
      stats_.trials += range.count;
    }
    slot.job.reset();
    slot.idle_since = now;
    slot.returned_at = now;
  }

  const SimulatedWorkerOptions options_;
  const std::string worker_id_;
  const std::string worker_name_;
  protocol::Participant participant_;
  protocol::Writer<protocol::WorkerStatus> status_writer_;
  protocol::Writer<protocol::JobResult> result_writer_;
  protocol::Reader<protocol::JobAssignment> job_reader_;
  protocol::Reader<protocol::WorkerNotice> notice_reader_;
  protocol::WaitSet waitset_;
  std::vector<SimulatedSlot> slots_;
  std::map<std::int32_t, std::uint64_t> last_assignment_;
  worker::PreparedPointCache points_{64};
  std::map<std::tuple<std::int64_t, std::int64_t, std::int64_t, std::int32_t>,
           std::vector<core::TrialBlockSummary>>
      summaries_;
  std::int64_t trials_executed_ = 0;
  SlotStats stats_;
};

}  // namespace

void SlotStats::add(const SlotStats& other) {
  jobs += other.jobs;
  trials += other.trials;
  slot_seconds += other.slot_seconds;
  idle_seconds += other.idle_seconds;
  malformed += other.malformed;
  assignment_latencies.insert(assignment_latencies.end(), other.assignment_latencies.begin(),
                              other.assignment_latencies.end());
}

SlotStats run_simulated_worker(const SimulatedWorkerOptions& options,
                               const std::atomic<bool>& stop) {
  SimulatedWorker worker(options);
  return worker.run(stop);
}

}  // namespace bikeofc::bench
