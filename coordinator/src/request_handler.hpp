#pragma once
// The coordinator's requests and their replies: submit (through the ExperimentIntake, answered
// once it accepted the spec), cancel, resume, status and workers. A repeated request is
// answered again from the replies remembered (the last 1024 cancels, resumes and submits),
// never redone. What a request does to an experiment, RunningExperiments does.

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "bikeofc/coordinator/coordinator_service.hpp"
#include "bikeofc/coordinator/job_scheduler.hpp"
#include "bikeofc/protocol/endpoints.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "experiment_intake.hpp"
#include "refusal_log.hpp"
#include "running_experiments.hpp"
#include "worker_registry.hpp"

namespace bikeofc::coordinator {

class RequestHandler {
 public:
  RequestHandler(const protocol::Participant& participant, const CoordinatorOptions& options,
                 std::string coordinator_id, const std::string& core_version,
                 storage::ResultStore& store, const JobScheduler& scheduler,
                 const WorkerRegistry& workers, const RefusalLog& refusals,
                 RunningExperiments& experiments);

  /// One request from the loop, answered now (a submission: once the intake accepted it).
  void handle(const protocol::Request& request);
  /// While the loop waits for another process's database lock (the wait hook,
  /// database_waits.hpp, on the loop's thread): answers status and workers, status from a
  /// read-only connection of its own (WAL readers do not wait for a writer; the waiting
  /// connection must not be used). False: the request waits for the loop (handle).
  bool answer_while_waiting(const protocol::Request& request);
  /// Answers the submissions the intake has accepted, and runs their experiments.
  void take_accepted();

 private:
  void remember_reply(const protocol::Reply& reply);
  void send_reply(const protocol::Reply& reply);
  /// `store`: the coordinator's own, or while that waits for a lock the wait hook's.
  std::string status(std::int64_t id, storage::ResultStore& store) const;
  /// Placements with less than a third of their allowance left, or overdue.
  nlohmann::json stuck_jobs() const;

  const CoordinatorOptions& options_;
  const std::string coordinator_id_;
  storage::ResultStore& store_;
  const JobScheduler& scheduler_;
  const WorkerRegistry& workers_;
  const RefusalLog& refusals_;
  RunningExperiments& experiments_;
  ExperimentIntake intake_;
  protocol::Writer<protocol::Reply> reply_writer_;
  std::unique_ptr<storage::ResultStore> waiting_store_;  // answer_while_waiting's, read-only
  std::map<std::string, protocol::Reply> replies_by_request_;
  std::deque<std::string> reply_order_;
};

}  // namespace bikeofc::coordinator
