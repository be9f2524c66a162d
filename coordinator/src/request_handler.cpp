#include "request_handler.hpp"

#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bikeofc/coordinator/job_plan.hpp"
#include "bikeofc/kinds/coordinator_kinds.hpp"
#include "bikeofc/storage/database_waits.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "coordinator_log.hpp"

namespace bikeofc::coordinator {

using Clock = std::chrono::steady_clock;
using nlohmann::json;
using protocol::Reply;
using protocol::ReplyStatus;
using protocol::Request;
using protocol::RequestKind;
using storage::ExperimentStatus;

RequestHandler::RequestHandler(const protocol::Participant& participant,
                               const CoordinatorOptions& options, std::string coordinator_id,
                               const std::string& core_version, storage::ResultStore& store,
                               const JobScheduler& scheduler, const WorkerRegistry& workers,
                               const RefusalLog& refusals, RunningExperiments& experiments)
    : options_(options),
      coordinator_id_(std::move(coordinator_id)),
      store_(store),
      scheduler_(scheduler),
      workers_(workers),
      refusals_(refusals),
      experiments_(experiments),
      intake_(options.database_path, options.limits, core_version, options.testing_intake_pause),
      reply_writer_(participant) {}

void RequestHandler::handle(const Request& request) {
  // A client repeats a request it got no reply to: answer it again, do not redo it.
  if (auto done = replies_by_request_.find(request.request_id); done != replies_by_request_.end()) {
    send_reply(done->second);
    return;
  }
  if (request.kind == RequestKind::submit) {
    if (!intake_.pending(request.request_id)) {
      log("request " + request.request_id + " from " + request.client + ": submit (" +
          std::to_string(request.text.size()) + " bytes)");
      intake_.submit(request.request_id, request.text,
                     request.experiment_id == protocol::kSubmitFreshCopies);
    }
    return;  // answered when the intake has accepted it
  }
  Reply reply;
  reply.request_id = request.request_id;
  reply.coordinator_id = coordinator_id_;
  try {
    switch (request.kind) {
      case RequestKind::submit:
        break;
      case RequestKind::cancel:
        reply.text = experiments_.cancel(request.experiment_id);
        break;
      case RequestKind::resume:
        reply.text = experiments_.resume(request.experiment_id);
        break;
      case RequestKind::status:
        reply.text = status(request.experiment_id, store_);
        break;
      case RequestKind::workers:
        reply.text = workers_.workers_answer();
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

bool RequestHandler::answer_while_waiting(const Request& request) {
  if (replies_by_request_.contains(request.request_id) ||
      (request.kind != RequestKind::status && request.kind != RequestKind::workers)) {
    return false;
  }
  Reply reply;
  reply.request_id = request.request_id;
  reply.coordinator_id = coordinator_id_;
  try {
    if (!waiting_store_) {
      waiting_store_ = std::make_unique<storage::ResultStore>(options_.database_path,
                                                              storage::OpenMode::read_only);
    }
    reply.text = request.kind == RequestKind::status
                     ? status(request.experiment_id, *waiting_store_)
                     : workers_.workers_answer();
  } catch (const std::invalid_argument& error) {
    reply.status = ReplyStatus::invalid;
    reply.message = error.what();
  } catch (const std::exception& error) {
    reply.status = ReplyStatus::error;
    reply.message = error.what();
  }
  send_reply(reply);
  return true;
}

void RequestHandler::take_accepted() {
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
      if (const Experiment* live = experiments_.running(existing.id); live && !live->failure) {
        log("experiment " + std::to_string(existing.id) + ": submitted again, running already");
        continue;
      }
      try {
        log("experiment " + std::to_string(existing.id) +
            ": submitted again, continuing it: " + experiments_.resume(existing.id));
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
          std::visit([&accepted = experiment]<class Kind>(
                         const Kind&) { return CoordinatorKind<Kind>::accepted(accepted); },
                     experiment.computation));
      experiments_.add_accepted(id, std::move(experiment));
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

void RequestHandler::remember_reply(const Reply& reply) {
  replies_by_request_[reply.request_id] = reply;
  reply_order_.push_back(reply.request_id);
  if (reply_order_.size() > 1024) {
    replies_by_request_.erase(reply_order_.front());
    reply_order_.pop_front();
  }
}

void RequestHandler::send_reply(const Reply& reply) {
  try {
    reply_writer_.write(reply);
  } catch (const std::exception& error) {
    log(std::string("cannot send a reply: ") + error.what());
  }
}

/// `store`: the coordinator's own, or while that waits for a lock the wait hook's.
std::string RequestHandler::status(std::int64_t id, storage::ResultStore& store) const {
  json list = json::array();
  for (const storage::ExperimentRow& row : store.experiments()) {
    if (id != 0 && row.id != id) continue;
    namespace key = storage::progress_key;
    json entry = storage::progress_json(row);
    entry[key::rate] = 0.0;
    if (const Experiment* live = experiments_.running(row.id)) {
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
        if (const std::string* why = experiments_.why_not_resumable(row.id))
          entry[key::message] = *why;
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
              {"workers_refused", workers_.refused_json()},
              {"stuck_jobs", stuck_jobs()},
              {"refused_messages", refusals_.summary()},
              {"experiments", list}}
      .dump();
}

/// Placements with less than a third of their allowance left, or overdue.
json RequestHandler::stuck_jobs() const {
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

}  // namespace bikeofc::coordinator
