#include "worker_registry.hpp"

#include <nlohmann/json.hpp>

#include "bikeofc/core/build_info.hpp"
#include "coordinator_log.hpp"

namespace bikeofc::coordinator {

using nlohmann::json;
using protocol::JobAssignment;
using protocol::WorkerStatus;

json placement_json(const Job& job, const PlacementView& placed) {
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

WorkerRegistry::WorkerRegistry(const protocol::Participant& participant, JobScheduler& scheduler,
                               RefusalLog& refusals, WorkerLimits limits,
                               std::string coordinator_id, std::string core_version,
                               int testing_job_writer_failures)
    : participant_(participant),
      scheduler_(scheduler),
      refusals_(refusals),
      coordinator_id_(std::move(coordinator_id)),
      core_version_(std::move(core_version)),
      notice_writer_(participant),
      roster_(limits),
      testing_job_writer_failures_(testing_job_writer_failures) {}

void WorkerRegistry::on_status(const WorkerStatus& status, std::uint64_t sender,
                               Clock::time_point now) {
  const bool stopping = status.state == protocol::WorkerState::stopping;
  const StatusDecision decision = roster_.on_status(status.worker_id, sender, stopping);
  switch (decision) {
    case StatusDecision::join:
      worker_joined(status, sender);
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

bool WorkerRegistry::liveness_check_due(bool instance_ended, Clock::time_point now) {
  if (!instance_ended && now - last_liveness_check_ < std::chrono::seconds(1)) return false;
  last_liveness_check_ = now;
  return true;
}

void WorkerRegistry::remove_departed(const std::set<std::uint64_t>& live_senders) {
  for (const std::string& worker_id : roster_.departed(live_senders)) {
    worker_gone(worker_id, "is gone (left, or its lease expired)");
  }
}

std::size_t WorkerRegistry::accepted_slots() const {
  std::size_t slots = 0;
  for (const auto& [id, link] : workers_)
    slots += link.accepted ? static_cast<std::size_t>(link.status.slots) : 0;
  return slots;
}

bool WorkerRegistry::can_send(const std::string& worker_id) {
  auto it = workers_.find(worker_id);
  if (it == workers_.end() || !it->second.accepted) return false;
  WorkerLink& link = it->second;
  if (!link.matched) link.matched = link.job_writer->matched_readers() > 0;
  return link.matched;
}

std::string WorkerRegistry::name_of(const std::string& worker_id) const {
  auto it = workers_.find(worker_id);
  return it != workers_.end() ? it->second.status.worker_name : worker_id;
}

void WorkerRegistry::worker_updated(const WorkerStatus& status, Clock::time_point now) {
  auto it = workers_.find(status.worker_id);
  if (it == workers_.end()) return;
  WorkerLink& link = it->second;
  link.status = status;
  if (link.accepted) {
    scheduler_.add_worker(status.worker_id, status.worker_name, roster_.usable_slots(status.slots),
                          link.sender);
    scheduler_.report_progress(status.worker_id, status.progress, now);
  }
}

void WorkerRegistry::worker_joined(const WorkerStatus& status, std::uint64_t sender) {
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

void WorkerRegistry::worker_gone(const std::string& worker_id, const std::string& why) {
  roster_.remove(worker_id);
  auto it = workers_.find(worker_id);
  if (it == workers_.end()) return;
  const std::size_t requeued = scheduler_.remove_worker(worker_id);
  log("worker " + it->second.status.worker_name + " (" + worker_id + ") " + why + "; " +
      std::to_string(requeued) + " unfinished jobs re-queued");
  workers_.erase(it);  // deleting its job writer also drops the worker's job instances
}

json WorkerRegistry::refused_json() const {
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

std::string WorkerRegistry::workers_answer() const {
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
  for (const json& refused : refused_json()) list.push_back(refused);
  return json{{"coordinator", coordinator_id_}, {"workers", list}}.dump();
}

}  // namespace bikeofc::coordinator
