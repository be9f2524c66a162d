#pragma once
// The workers the coordinator knows: every WorkerStatus judged by its sender first
// (WorkerRoster), a worker admitted only with the coordinator's core version and a job
// writer in its partition, its slots and progress handed to the JobScheduler, a worker lost
// when its participant has no status writer left, and what a `workers` request answers.
// Nothing another participant writes in a worker's name, a "stopping" or a disposed
// instance included, changes that worker.

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <set>
#include <string>

#include "bikeofc/coordinator/job_scheduler.hpp"
#include "bikeofc/coordinator/worker_roster.hpp"
#include "bikeofc/protocol/endpoints.hpp"
#include "refusal_log.hpp"

namespace bikeofc::coordinator {

/// The DDS side of a worker: its partition's job writer, and what we learned of it.
struct WorkerLink {
  protocol::WorkerStatus status;
  std::uint64_t sender = 0;  // its DDS participant
  bool accepted = false;
  bool matched = false;  // its job reader matched our writer in its partition
  std::string refusal;   // why it is not accepted (another core version), for status and workers
  std::unique_ptr<protocol::Writer<protocol::JobAssignment>> job_writer;
};

/// A placement for status and workers: its job ("work" as protocol::to_string says it,
/// and for trials "first_trial" and "count") and how far it got.
nlohmann::json placement_json(const Job& job, const PlacementView& placed);

class WorkerRegistry {
 public:
  using Clock = std::chrono::steady_clock;

  /// `testing_job_writer_failures`: for tests only, the first that many job writers fail.
  WorkerRegistry(const protocol::Participant& participant, JobScheduler& scheduler,
                 RefusalLog& refusals, WorkerLimits limits, std::string coordinator_id,
                 std::string core_version, int testing_job_writer_failures);

  /// One WorkerStatus from DDS participant `sender`: a join, an update, a leave, or refused.
  void on_status(const protocol::WorkerStatus& status, std::uint64_t sender, Clock::time_point now);
  /// Whether to look for workers gone without a word: when a status instance ended, and
  /// every second besides (then it counts as looked).
  bool liveness_check_due(bool instance_ended, Clock::time_point now);
  /// Every worker whose participant is not in `live_senders` (those with a matched status
  /// writer) is gone: it left, or its lease expired.
  void remove_departed(const std::set<std::uint64_t>& live_senders);

  /// The slots of the accepted workers.
  std::size_t accepted_slots() const;
  /// Whether a job can be written to the worker now: accepted, and its job reader matched.
  bool can_send(const std::string& worker_id);
  /// A worker the scheduler placed a job on (accepted: it has a job writer).
  const WorkerLink& at(const std::string& worker_id) const { return workers_.at(worker_id); }
  /// The worker's name, or its id if it is not known (any more).
  std::string name_of(const std::string& worker_id) const;

  /// The workers refused (another core version) with the reason, as workers_answer lists them.
  nlohmann::json refused_json() const;
  /// The answer to a `workers` request: this coordinator and every worker, refused ones last.
  std::string workers_answer() const;

 private:
  void worker_updated(const protocol::WorkerStatus& status, Clock::time_point now);
  void worker_joined(const protocol::WorkerStatus& status, std::uint64_t sender);
  void worker_gone(const std::string& worker_id, const std::string& why);

  const protocol::Participant& participant_;
  JobScheduler& scheduler_;
  RefusalLog& refusals_;
  const std::string coordinator_id_;
  const std::string core_version_;
  protocol::Writer<protocol::WorkerNotice> notice_writer_;  // a rejected worker is told why
  std::map<std::string, WorkerLink> workers_;
  WorkerRoster roster_;  // who owns each worker id (judges every WorkerStatus)
  Clock::time_point last_liveness_check_ = Clock::now();
  int testing_job_writer_failures_ = 0;
};

}  // namespace bikeofc::coordinator
