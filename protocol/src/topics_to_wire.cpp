// Every topic's message as its wire type (wire_format.hpp), for a writer.

#include <variant>

#include "record_wire.hpp"
#include "wire_format.hpp"

namespace bikeofc::protocol::wire {

namespace {

// The wire structs point into the message's own strings: dds_write only reads them.
char* wire_string(const std::string& text) { return const_cast<char*>(text.c_str()); }

// A sequence over a holder's storage, which outlives the write.
template <class Element, class Sequence>
void sequence_over(std::vector<Element>& storage, Sequence& sequence) {
  sequence._maximum = sequence._length = static_cast<std::uint32_t>(storage.size());
  sequence._buffer = storage.data();
  sequence._release = false;
}

// A job's work: only a trial job carries a member (its range); a stability job is the
// discriminator alone.
void work_to_wire(const JobWork& work, bikeofc_msg_JobWork& wire) {
  if (const auto* trials = std::get_if<TrialRange>(&work)) {
    wire._d = bikeofc_msg_JOB_TRIALS;
    wire._u.trials.first_trial = trials->first_trial;
    wire._u.trials.count = trials->count;
    wire._u.trials.summarize = trials->summarize;
  } else {
    wire._d = bikeofc_msg_JOB_STABILITY;
  }
}

using ResultHolder = WireFormat<JobResult>::Holder;

// A job's outcome, of its kind, into the result's holder.
void outcome_to_wire(const std::vector<TrialOutcome>& trials, ResultHolder& holder) {
  holder.wire.outcome._d = bikeofc_msg_JOB_TRIALS;
  holder.outcomes.resize(trials.size());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    bikeofc_msg_TrialOutcome& outcome = holder.outcomes[i];
    outcome.trial = trials[i].trial;
    to_wire(trials[i].result, outcome);
    outcome.run_seconds = trials[i].run_seconds;
  }
  sequence_over(holder.outcomes, holder.wire.outcome._u.trials);
}
void outcome_to_wire(const std::vector<core::TrialBlockSummary>& blocks, ResultHolder& holder) {
  holder.wire.outcome._d = bikeofc_msg_JOB_TRIAL_SUMMARY;
  holder.blocks.resize(blocks.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) to_wire(blocks[i], holder.blocks[i]);
  sequence_over(holder.blocks, holder.wire.outcome._u.blocks);
}
void outcome_to_wire(const StabilityOutcome& analysis, ResultHolder& holder) {
  holder.wire.outcome._d = bikeofc_msg_JOB_STABILITY;
  bikeofc_msg_StabilityOutcome& outcome = holder.wire.outcome._u.stability;
  to_wire(analysis.stability.sampled, outcome.sampled);
  outcome.continuous = nullptr;
  if (analysis.stability.continuous) {
    to_wire(*analysis.stability.continuous, holder.continuous);
    outcome.continuous = &holder.continuous;
  }
  outcome.run_seconds = analysis.run_seconds;
}

}  // namespace

void WireFormat<WorkerStatus>::to_wire(const WorkerStatus& m, Holder& holder) {
  Wire& w = holder.wire;
  w.worker_id = wire_string(m.worker_id);
  w.protocol_version = protocol_version;
  w.worker_name = wire_string(m.worker_name);
  w.core_version = wire_string(m.core_version);
  w.build_flags = wire_string(m.build_flags);
  w.slots = m.slots;
  w.state = m.state == WorkerState::ready ? bikeofc_msg_WORKER_READY : bikeofc_msg_WORKER_STOPPING;
  w.trials_executed = m.trials_executed;
  holder.progress.resize(m.progress.size());
  for (std::size_t i = 0; i < m.progress.size(); ++i) {
    holder.progress[i].slot = m.progress[i].slot;
    holder.progress[i].assignment_id = m.progress[i].assignment_id;
    holder.progress[i].trials_done = m.progress[i].trials_done;
  }
  sequence_over(holder.progress, w.progress);
}

WireFormat<JobAssignment>::Wire WireFormat<JobAssignment>::to_wire(const JobAssignment& m) {
  Wire w{};
  w.worker_id = wire_string(m.worker_id);
  w.slot = m.slot;
  w.protocol_version = protocol_version;
  w.coordinator_id = wire_string(m.coordinator_id);
  w.assignment_id = m.assignment_id;
  w.experiment_id = m.experiment_id;
  w.point = m.point;
  w.seed = m.seed;
  work_to_wire(m.work, w.work);
  w.point_json = wire_string(m.point_json);
  w.nonce = m.nonce;
  return w;
}

void WireFormat<JobResult>::to_wire(const JobResult& m, Holder& holder) {
  Wire& w = holder.wire;
  w.protocol_version = protocol_version;
  w.worker_id = wire_string(m.worker_id);
  w.worker_name = wire_string(m.worker_name);
  w.coordinator_id = wire_string(m.coordinator_id);
  w.assignment_id = m.assignment_id;
  w.nonce = m.nonce;
  w.slot = m.slot;
  w.experiment_id = m.experiment_id;
  w.point = m.point;
  work_to_wire(m.work, w.work);
  w.ok = m.ok;
  w.error = wire_string(m.error);
  w.core_version = wire_string(m.core_version);
  w.build_flags = wire_string(m.build_flags);
  std::visit([&holder](const auto& outcome) { outcome_to_wire(outcome, holder); }, m.outcome);
}

WireFormat<Request>::Wire WireFormat<Request>::to_wire(const Request& m) {
  Wire w{};
  w.protocol_version = protocol_version;
  w.request_id = wire_string(m.request_id);
  w.client = wire_string(m.client);
  switch (m.kind) {
    case RequestKind::submit:
      w.kind = bikeofc_msg_REQUEST_SUBMIT;
      break;
    case RequestKind::cancel:
      w.kind = bikeofc_msg_REQUEST_CANCEL;
      break;
    case RequestKind::status:
      w.kind = bikeofc_msg_REQUEST_STATUS;
      break;
    case RequestKind::workers:
      w.kind = bikeofc_msg_REQUEST_WORKERS;
      break;
    case RequestKind::resume:
      w.kind = bikeofc_msg_REQUEST_RESUME;
      break;
  }
  w.experiment_id = m.experiment_id;
  w.text = wire_string(m.text);
  return w;
}

WireFormat<Reply>::Wire WireFormat<Reply>::to_wire(const Reply& m) {
  Wire w{};
  w.protocol_version = protocol_version;
  w.request_id = wire_string(m.request_id);
  w.coordinator_id = wire_string(m.coordinator_id);
  w.status = m.status == ReplyStatus::ok        ? bikeofc_msg_REPLY_OK
             : m.status == ReplyStatus::invalid ? bikeofc_msg_REPLY_INVALID
                                                : bikeofc_msg_REPLY_ERROR;
  w.message = wire_string(m.message);
  w.text = wire_string(m.text);
  return w;
}

WireFormat<WorkerNotice>::Wire WireFormat<WorkerNotice>::to_wire(const WorkerNotice& m) {
  Wire w{};
  w.protocol_version = protocol_version;
  w.worker_id = wire_string(m.worker_id);
  w.coordinator_id = wire_string(m.coordinator_id);
  w.kind = bikeofc_msg_NOTICE_REJECTED;
  w.message = wire_string(m.message);
  return w;
}

WireFormat<CoordinatorAnnouncement>::Wire WireFormat<CoordinatorAnnouncement>::to_wire(
    const CoordinatorAnnouncement& m) {
  Wire w{};
  w.coordinator_id = wire_string(m.coordinator_id);
  w.protocol_version = protocol_version;
  w.host = wire_string(m.host);
  w.pid = m.pid;
  w.database_path = wire_string(m.database_path);
  w.started_at = wire_string(m.started_at);
  return w;
}

}  // namespace bikeofc::protocol::wire
