#include "bikeofc/coordinator/job_scheduler.hpp"

#include <algorithm>
#include <limits>

namespace bikeofc::coordinator {
namespace {

double seconds_between(SchedulerClock::time_point from, SchedulerClock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

SchedulerClock::time_point after(SchedulerClock::time_point start, double seconds) {
  return start + std::chrono::duration_cast<SchedulerClock::duration>(
                     std::chrono::duration<double>(seconds));
}

// Measured per-point result times kept at most: points far behind the sweep's front are
// not asked about again, so forgetting the lowest indices first loses nothing useful.
constexpr std::size_t max_points_remembered = 4096;

}  // namespace

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::accepted:
      return "accepted";
    case Verdict::unknown:
      return "no such assignment outstanding";
    case Verdict::wrong_worker:
      return "not from the worker it was assigned to";
    case Verdict::wrong_nonce:
      return "wrong nonce";
    case Verdict::mismatched_job:
      return "work other than the assignment's";
  }
  return "?";
}

const char* to_string(WorkerState state) {
  switch (state) {
    case WorkerState::active:
      return "active";
    case WorkerState::quarantined:
      return "quarantined";
  }
  return "?";
}

JobScheduler::JobScheduler(const SchedulerOptions& options, std::uint64_t nonce_seed)
    : options_(options), nonces_(nonce_seed) {}

// ---- workers ----------------------------------------------------------------------------

void JobScheduler::add_worker(const std::string& worker_id, const std::string& name,
                              std::int32_t slots, std::uint64_t sender) {
  auto [it, is_new] = workers_.try_emplace(worker_id);
  WorkerRecord& worker = it->second;
  if (is_new) {
    worker.name = name;
    worker.sender = sender;
  }
  if (static_cast<std::size_t>(std::max(slots, 0)) > worker.slots.size()) {
    worker.slots.resize(static_cast<std::size_t>(slots));
  }
}

bool JobScheduler::has_worker(const std::string& worker_id) const {
  return workers_.contains(worker_id);
}

std::size_t JobScheduler::remove_worker(const std::string& worker_id) {
  auto worker = workers_.find(worker_id);
  if (worker == workers_.end()) return 0;
  std::size_t requeued = 0;
  for (const auto& slot : worker->second.slots) {
    if (!slot) continue;
    auto placed = outstanding_.find(*slot);
    if (placed == outstanding_.end()) continue;  // retired: its job is back in the queue already
    requeue_front(std::move(placed->second.queued));
    end_placement(placed);
    ++requeued;
  }
  workers_.erase(worker);
  return requeued;
}

void JobScheduler::report_progress(const std::string& worker_id,
                                   const std::vector<protocol::SlotProgress>& progress,
                                   SchedulerClock::time_point now) {
  auto worker = workers_.find(worker_id);
  if (worker == workers_.end()) return;
  WorkerRecord& record = worker->second;
  std::set<std::uint64_t> running;
  for (const protocol::SlotProgress& entry : progress) {
    running.insert(entry.assignment_id);
    auto placed = outstanding_.find(entry.assignment_id);
    if (placed == outstanding_.end() || placed->second.placement.worker_id != worker_id) continue;
    Outstanding& outstanding = placed->second;
    if (entry.trials_done <= outstanding.trials_done) continue;
    // A trial job's progress (an analysis reports none until its result).
    const std::int32_t results = protocol::result_count(outstanding.placement.job.work);
    outstanding.trials_done = std::min(entry.trials_done, results);
    const auto left = results - outstanding.trials_done;
    outstanding.deadline =
        std::max(outstanding.deadline,
                 after(now, allowance_seconds(outstanding.placement.job, std::max(left, 1))));
  }
  // A retired placement the worker no longer runs will never be answered: free its slot.
  for (std::size_t slot = 0; slot < record.slots.size(); ++slot) {
    const auto& held = record.slots[slot];
    if (held && record.retired.contains(*held) && !running.contains(*held)) {
      release_slot(record, static_cast<std::int32_t>(slot), *held);
    }
  }
}

// ---- jobs -------------------------------------------------------------------------------

void JobScheduler::enqueue(const std::vector<Job>& jobs, double estimated_result_seconds) {
  for (const Job& job : jobs) {
    estimated_seconds_.try_emplace(job.experiment_id, estimated_result_seconds);
    queue_.push_back(QueuedJob{job, 0, {}, {}});
    ++queued_count_[job.experiment_id];
  }
}

void JobScheduler::drop_experiment(std::int64_t experiment_id) {
  std::erase_if(queue_,
                [&](const QueuedJob& queued) { return queued.job.experiment_id == experiment_id; });
  queued_count_.erase(experiment_id);
  for (auto it = outstanding_.begin(); it != outstanding_.end();) {
    if (it->second.placement.job.experiment_id != experiment_id) {
      ++it;
      continue;
    }
    // The worker is still computing it: the slot stays held until it answers or leaves.
    if (auto worker = workers_.find(it->second.placement.worker_id); worker != workers_.end()) {
      worker->second.retired.insert(it->first);
    }
    it = end_placement(it);
  }
  estimated_seconds_.erase(experiment_id);
  measured_seconds_.erase(experiment_id);
  std::erase_if(point_seconds_,
                [&](const auto& entry) { return entry.first.first == experiment_id; });
}

std::int64_t JobScheduler::queued_jobs(std::int64_t experiment_id) const {
  const auto count = queued_count_.find(experiment_id);
  return count == queued_count_.end() ? 0 : count->second;
}

std::int64_t JobScheduler::outstanding_jobs(std::int64_t experiment_id) const {
  const auto count = running_count_.find(experiment_id);
  return count == running_count_.end() ? 0 : count->second;
}

/// A job `worker_id` may run: one that has not failed on it, or one that has failed on
/// every active worker (then any worker will do).
bool JobScheduler::may_run(const QueuedJob& queued, const std::string& worker_id) const {
  if (!queued.failed_on.contains(worker_id)) return true;
  return std::all_of(workers_.begin(), workers_.end(), [&](const auto& entry) {
    return entry.second.state != WorkerState::active || queued.failed_on.contains(entry.first);
  });
}

/// The fair share (job_scheduler.hpp): of the experiments with a job `worker_id` may run,
/// the one with the fewest jobs running now (ties: the oldest, the lowest id), and of its
/// jobs the first in the queue. The scan stops once it has seen a job of every experiment
/// with queued jobs (with one experiment: at its first job, first come, first served).
std::deque<JobScheduler::QueuedJob>::iterator JobScheduler::choose_job(
    const std::string& worker_id) {
  const std::size_t queued_experiments = queued_count_.size();
  std::map<std::int64_t, std::deque<QueuedJob>::iterator> first_of;  // by experiment
  for (auto it = queue_.begin(); it != queue_.end() && first_of.size() < queued_experiments; ++it) {
    if (!first_of.contains(it->job.experiment_id) && may_run(*it, worker_id))
      first_of.emplace(it->job.experiment_id, it);
  }
  auto chosen = queue_.end();
  std::int64_t fewest = std::numeric_limits<std::int64_t>::max();
  for (const auto& [experiment_id, first] : first_of) {  // oldest first: ties keep it
    const std::int64_t now_running = outstanding_jobs(experiment_id);
    if (now_running < fewest) {
      fewest = now_running;
      chosen = first;
    }
  }
  return chosen;
}

std::vector<Placement> JobScheduler::place(
    SchedulerClock::time_point now, const std::function<bool(const std::string&)>& can_send) {
  std::vector<Placement> placements;
  if (queue_.empty()) return placements;
  for (auto& [worker_id, worker] : workers_) {
    if (queue_.empty()) break;
    if (worker.state != WorkerState::active) continue;
    bool asked = false;
    for (std::size_t slot = 0; slot < worker.slots.size() && !queue_.empty(); ++slot) {
      if (worker.slots[slot]) continue;
      if (!asked) {
        if (!can_send(worker_id)) break;
        asked = true;
      }
      auto chosen = choose_job(worker_id);
      if (chosen == queue_.end()) break;
      const std::int64_t experiment_id = chosen->job.experiment_id;
      ++running_count_[experiment_id];
      if (--queued_count_[experiment_id] == 0) queued_count_.erase(experiment_id);
      Outstanding outstanding;
      outstanding.queued = std::move(*chosen);
      queue_.erase(chosen);
      Placement& placement = outstanding.placement;
      placement.worker_id = worker_id;
      placement.slot = static_cast<std::int32_t>(slot);
      placement.assignment_id = ++last_assignment_id_;
      placement.nonce = nonces_();
      placement.job = outstanding.queued.job;
      outstanding.placed = now;
      outstanding.deadline =
          after(now, allowance_seconds(placement.job, protocol::result_count(placement.job.work)));
      worker.slots[slot] = placement.assignment_id;
      placements.push_back(placement);
      outstanding_.emplace(placement.assignment_id, std::move(outstanding));
    }
  }
  return placements;
}

void JobScheduler::unplace(const Placement& placement) {
  auto placed = outstanding_.find(placement.assignment_id);
  if (placed == outstanding_.end()) return;
  requeue_front(std::move(placed->second.queued));
  end_placement(placed);
  if (auto worker = workers_.find(placement.worker_id); worker != workers_.end()) {
    release_slot(worker->second, placement.slot, placement.assignment_id);
  }
}

Verdict JobScheduler::settle(const ResultClaim& claim, ScheduledJob& settled) {
  auto placed = outstanding_.find(claim.assignment_id);
  if (placed == outstanding_.end()) {
    // A late answer for a retired placement still frees the slot it held, if it really
    // comes from that worker.
    if (auto worker = workers_.find(claim.worker_id);
        worker != workers_.end() && worker->second.sender == claim.sender &&
        worker->second.retired.contains(claim.assignment_id)) {
      for (std::size_t slot = 0; slot < worker->second.slots.size(); ++slot) {
        if (worker->second.slots[slot] == claim.assignment_id) {
          release_slot(worker->second, static_cast<std::int32_t>(slot), claim.assignment_id);
        }
      }
    }
    return Verdict::unknown;
  }
  const Placement& placement = placed->second.placement;
  auto worker = workers_.find(placement.worker_id);
  if (claim.worker_id != placement.worker_id || worker == workers_.end() ||
      worker->second.sender != claim.sender) {
    return Verdict::wrong_worker;
  }
  if (claim.nonce != placement.nonce) return Verdict::wrong_nonce;
  const Job& expected = placement.job;
  if (claim.job.experiment_id != expected.experiment_id || claim.job.point != expected.point ||
      claim.job.work != expected.work) {
    return Verdict::mismatched_job;
  }
  release_slot(worker->second, placement.slot, placement.assignment_id);
  ++worker->second.jobs_done;
  worker->second.missed_in_a_row = 0;
  settled = std::move(placed->second.queued);
  end_placement(placed);
  return Verdict::accepted;
}

std::optional<GivenUp> JobScheduler::job_failed(ScheduledJob settled, const std::string& worker_id,
                                                const std::string& error) {
  ++settled.attempts;
  settled.failed_on.insert(worker_id);
  settled.last_error = error;
  if (settled.attempts < options_.max_attempts) {
    requeue_front(std::move(settled));
    return std::nullopt;
  }
  return GivenUp{settled.job, settled.attempts, error};
}

void JobScheduler::record_result_seconds(std::int64_t experiment_id, std::int64_t point,
                                         double seconds_per_result) {
  if (!(seconds_per_result >= 0.0)) return;
  auto [measured, is_new] = measured_seconds_.try_emplace(experiment_id, seconds_per_result);
  if (!is_new) measured->second = 0.8 * measured->second + 0.2 * seconds_per_result;
  point_seconds_[{experiment_id, point}] = seconds_per_result;
  if (point_seconds_.size() > max_points_remembered) point_seconds_.erase(point_seconds_.begin());
}

// ---- deadlines --------------------------------------------------------------------------

double JobScheduler::seconds_per_result(const Job& job) const {
  if (auto point = point_seconds_.find({job.experiment_id, job.point});
      point != point_seconds_.end()) {
    return point->second;
  }
  if (auto measured = measured_seconds_.find(job.experiment_id);
      measured != measured_seconds_.end()) {
    return measured->second;
  }
  if (auto estimated = estimated_seconds_.find(job.experiment_id);
      estimated != estimated_seconds_.end()) {
    return estimated->second;
  }
  return 1e-3;
}

double JobScheduler::allowance_seconds(const Job& job, std::int32_t results_left) const {
  const DeadlinePolicy& policy = options_.deadlines;
  const double expected = seconds_per_result(job) * static_cast<double>(results_left);
  return std::clamp(policy.safety_factor * expected, policy.floor_seconds, policy.cap_seconds);
}

std::vector<Expiry> JobScheduler::expire(SchedulerClock::time_point now) {
  std::vector<Expiry> expired;
  for (auto it = outstanding_.begin(); it != outstanding_.end();) {
    if (it->second.deadline > now) {
      ++it;
      continue;
    }
    Outstanding outstanding = it->second;  // a copy: end_placement reads its experiment
    it = end_placement(it);
    Expiry expiry;
    expiry.placement = outstanding.placement;
    expiry.waited_seconds = seconds_between(outstanding.placed, now);
    auto worker = workers_.find(outstanding.placement.worker_id);
    if (worker != workers_.end()) {
      WorkerRecord& record = worker->second;
      record.retired.insert(outstanding.placement.assignment_id);
      ++record.deadlines_missed;
      ++record.missed_in_a_row;
      if (record.state == WorkerState::active &&
          record.missed_in_a_row >= options_.deadlines.quarantine_after) {
        record.state = WorkerState::quarantined;
        expiry.quarantined = true;
      }
    }
    QueuedJob queued = std::move(outstanding.queued);
    ++queued.attempts;
    queued.failed_on.insert(outstanding.placement.worker_id);
    queued.last_error =
        "no result or progress within its deadline on " +
        (worker != workers_.end() ? worker->second.name : outstanding.placement.worker_id);
    if (queued.attempts >= options_.max_attempts) {
      expiry.given_up = GivenUp{queued.job, queued.attempts, queued.last_error};
    } else {
      requeue_front(std::move(queued));
    }
    expired.push_back(std::move(expiry));
  }
  // A quarantined worker's other placements would wait for the same fate: run them elsewhere.
  for (auto it = outstanding_.begin(); it != outstanding_.end();) {
    auto worker = workers_.find(it->second.placement.worker_id);
    if (worker == workers_.end() || worker->second.state != WorkerState::quarantined) {
      ++it;
      continue;
    }
    worker->second.retired.insert(it->first);
    requeue_front(std::move(it->second.queued));
    it = end_placement(it);
  }
  return expired;
}

void JobScheduler::count_results(const std::string& worker_id, std::int64_t trials,
                                 std::int64_t analyses) {
  auto worker = workers_.find(worker_id);
  if (worker == workers_.end()) return;
  worker->second.trials += trials;
  worker->second.analyses += analyses;
}

// ---- views ------------------------------------------------------------------------------

std::vector<WorkerView> JobScheduler::workers(SchedulerClock::time_point now) const {
  std::vector<WorkerView> views;
  for (const auto& [worker_id, record] : workers_) {
    WorkerView view;
    view.worker_id = worker_id;
    view.name = record.name;
    view.slots = static_cast<std::int32_t>(record.slots.size());
    view.blocked_slots = static_cast<std::int32_t>(std::count_if(
        record.slots.begin(), record.slots.end(),
        [&retired = record.retired](const auto& slot) { return slot && retired.contains(*slot); }));
    view.jobs_done = record.jobs_done;
    view.trials = record.trials;
    view.analyses = record.analyses;
    view.deadlines_missed = record.deadlines_missed;
    view.state = record.state;
    for (const auto& slot : record.slots) {
      if (!slot) continue;
      auto placed = outstanding_.find(*slot);
      if (placed == outstanding_.end()) continue;
      PlacementView current;
      current.placement = placed->second.placement;
      current.trials_done = placed->second.trials_done;
      current.running_seconds = seconds_between(placed->second.placed, now);
      current.seconds_to_deadline = seconds_between(now, placed->second.deadline);
      view.current.push_back(std::move(current));
    }
    views.push_back(std::move(view));
  }
  return views;
}

std::int64_t JobScheduler::blocked_slots() const {
  std::int64_t blocked = 0;
  for (const auto& [id, record] : workers_) {
    for (const auto& slot : record.slots) blocked += slot && record.retired.contains(*slot) ? 1 : 0;
  }
  return blocked;
}

std::size_t JobScheduler::active_workers() const {
  return static_cast<std::size_t>(
      std::count_if(workers_.begin(), workers_.end(),
                    [](const auto& entry) { return entry.second.state == WorkerState::active; }));
}

std::size_t JobScheduler::quarantined_workers() const { return workers_.size() - active_workers(); }

// ---- helpers ----------------------------------------------------------------------------

void JobScheduler::requeue_front(QueuedJob queued) {
  ++queued_count_[queued.job.experiment_id];
  queue_.push_front(std::move(queued));
}

std::map<std::uint64_t, JobScheduler::Outstanding>::iterator JobScheduler::end_placement(
    std::map<std::uint64_t, Outstanding>::iterator placed) {
  const std::int64_t experiment_id = placed->second.placement.job.experiment_id;
  if (auto count = running_count_.find(experiment_id);
      count != running_count_.end() && --count->second == 0)
    running_count_.erase(count);
  return outstanding_.erase(placed);
}

void JobScheduler::release_slot(WorkerRecord& worker, std::int32_t slot,
                                std::uint64_t assignment_id) {
  worker.retired.erase(assignment_id);
  if (slot >= 0 && static_cast<std::size_t>(slot) < worker.slots.size() &&
      worker.slots[static_cast<std::size_t>(slot)] == assignment_id) {
    worker.slots[static_cast<std::size_t>(slot)].reset();
  }
}

}  // namespace bikeofc::coordinator
