// The control plane's samples off the wire, validated: a worker's status, the coordinator's
// notices to workers and announcements, and the requests and replies between clients and the
// coordinator. A refusal names the field, its value and what is allowed.

#include "wire_format.hpp"

namespace bikeofc::protocol::wire {

namespace {

/// The most slots a worker may announce: bounds what its status may make the coordinator keep.
constexpr std::int32_t max_worker_slots = 4096;

std::optional<Refusal> misshapen_status(const bikeofc_msg_WorkerStatus& w) {
  if (from_wire_string(w.worker_id).empty()) return Refusal{"empty worker_id"};
  if (w.slots < 0 || w.slots > max_worker_slots)
    return Refusal{"slots = " + std::to_string(w.slots) + ": must be in [0, " +
                   std::to_string(max_worker_slots) + "]"};
  if (w.state != bikeofc_msg_WORKER_READY && w.state != bikeofc_msg_WORKER_STOPPING)
    return Refusal{"bad state"};
  if (w.progress._length > static_cast<std::uint32_t>(w.slots))
    return Refusal{"more progress entries than slots"};
  return std::nullopt;
}

}  // namespace

FromWire<WorkerStatus> WireFormat<WorkerStatus>::from_wire(const Wire& w) {
  if (auto refusal = wrong_version(w.protocol_version)) return *refusal;
  if (auto refusal = misshapen_status(w)) return *refusal;
  WorkerStatus m;
  m.worker_id = from_wire_string(w.worker_id);
  m.worker_name = from_wire_string(w.worker_name);
  m.core_version = from_wire_string(w.core_version);
  m.build_flags = from_wire_string(w.build_flags);
  m.slots = w.slots;
  m.state = w.state == bikeofc_msg_WORKER_READY ? WorkerState::ready : WorkerState::stopping;
  m.trials_executed = w.trials_executed;
  for (std::uint32_t i = 0; i < w.progress._length; ++i) {
    const bikeofc_msg_SlotProgress& p = w.progress._buffer[i];
    if (p.slot < 0 || p.slot >= w.slots || p.trials_done < 0) {
      return Refusal{"slot progress out of range (slot " + std::to_string(p.slot) +
                     ", trials_done " + std::to_string(p.trials_done) + ")"};
    }
    m.progress.push_back({p.slot, p.assignment_id, p.trials_done});
  }
  return m;
}

FromWire<WorkerNotice> WireFormat<WorkerNotice>::from_wire(const Wire& w) {
  if (auto refusal = wrong_version(w.protocol_version)) return *refusal;
  if (w.kind != bikeofc_msg_NOTICE_REJECTED) return Refusal{"unknown notice kind"};
  WorkerNotice m;
  m.worker_id = from_wire_string(w.worker_id);
  m.coordinator_id = from_wire_string(w.coordinator_id);
  m.kind = NoticeKind::rejected;
  m.message = from_wire_string(w.message);
  return m;
}

FromWire<CoordinatorAnnouncement> WireFormat<CoordinatorAnnouncement>::from_wire(const Wire& w) {
  if (auto refusal = wrong_version(w.protocol_version)) return *refusal;
  CoordinatorAnnouncement m;
  m.coordinator_id = from_wire_string(w.coordinator_id);
  m.host = from_wire_string(w.host);
  m.pid = w.pid;
  m.database_path = from_wire_string(w.database_path);
  m.started_at = from_wire_string(w.started_at);
  if (m.coordinator_id.empty()) return Refusal{"empty coordinator_id"};
  return m;
}

namespace {

std::optional<RequestKind> request_kind_from_wire(bikeofc_msg_RequestKind kind) {
  switch (kind) {
    case bikeofc_msg_REQUEST_SUBMIT:
      return RequestKind::submit;
    case bikeofc_msg_REQUEST_CANCEL:
      return RequestKind::cancel;
    case bikeofc_msg_REQUEST_STATUS:
      return RequestKind::status;
    case bikeofc_msg_REQUEST_WORKERS:
      return RequestKind::workers;
    case bikeofc_msg_REQUEST_RESUME:
      return RequestKind::resume;
  }
  return std::nullopt;  // bytes off the wire hold any value
}

std::optional<ReplyStatus> reply_status_from_wire(bikeofc_msg_ReplyStatus status) {
  switch (status) {
    case bikeofc_msg_REPLY_OK:
      return ReplyStatus::ok;
    case bikeofc_msg_REPLY_INVALID:
      return ReplyStatus::invalid;
    case bikeofc_msg_REPLY_ERROR:
      return ReplyStatus::error;
  }
  return std::nullopt;
}

}  // namespace

FromWire<Request> WireFormat<Request>::from_wire(const Wire& w) {
  if (auto refusal = wrong_version(w.protocol_version)) return *refusal;
  const std::optional<RequestKind> kind = request_kind_from_wire(w.kind);
  if (!kind) return Refusal{"unknown request kind " + std::to_string(static_cast<int>(w.kind))};
  Request m;
  m.request_id = from_wire_string(w.request_id);
  m.client = from_wire_string(w.client);
  m.kind = *kind;
  m.experiment_id = w.experiment_id;
  m.text = from_wire_string(w.text);
  if (m.request_id.empty()) return Refusal{"empty request_id"};
  return m;
}

FromWire<Reply> WireFormat<Reply>::from_wire(const Wire& w) {
  if (auto refusal = wrong_version(w.protocol_version)) return *refusal;
  const std::optional<ReplyStatus> status = reply_status_from_wire(w.status);
  if (!status) return Refusal{"unknown reply status"};
  Reply m;
  m.request_id = from_wire_string(w.request_id);
  m.coordinator_id = from_wire_string(w.coordinator_id);
  m.status = *status;
  m.message = from_wire_string(w.message);
  m.text = from_wire_string(w.text);
  return m;
}

}  // namespace bikeofc::protocol::wire
