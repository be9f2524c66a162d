#pragma once
// Each message's wire format: its generated type of schemas/bikeofc.idl, that type's
// descriptor, and the conversions both ways: to the wire (topics_to_wire.cpp) and from it
// with validation (control_from_wire.cpp, job_from_wire.cpp). The topics' names and QoS are
// the endpoints' (endpoints.cpp). A message with sequences converts into a Holder, which owns
// the sequences' storage; the others convert into the wire type itself. A wire type points
// into its message's strings: it lives no longer than the message, and is only read.

#include <utility>
#include <vector>

#include "bikeofc.h"  // generated from schemas/bikeofc.idl
#include "bikeofc/protocol/messages.hpp"
#include "from_wire.hpp"

namespace bikeofc::protocol::wire {

template <class Message>
struct WireFormat;

template <>
struct WireFormat<WorkerStatus> {
  using Wire = bikeofc_msg_WorkerStatus;
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_WorkerStatus_desc; }
  struct Holder {
    Wire wire{};
    std::vector<bikeofc_msg_SlotProgress> progress;
  };
  static void to_wire(const WorkerStatus& message, Holder& holder);
  static FromWire<WorkerStatus> from_wire(const Wire& wire);
};

template <>
struct WireFormat<JobAssignment> {
  using Wire = bikeofc_msg_JobAssignment;
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_JobAssignment_desc; }
  static Wire to_wire(const JobAssignment& message);
  static FromWire<JobAssignment> from_wire(const Wire& wire);
};

template <>
struct WireFormat<JobResult> {
  using Wire = bikeofc_msg_JobResult;
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_JobResult_desc; }
  struct Holder {
    Wire wire{};
    std::vector<bikeofc_msg_TrialOutcome> outcomes;
    std::vector<bikeofc_msg_TrialBlockSummary> blocks;
    bikeofc_msg_ContinuousStability continuous{};
  };
  static void to_wire(const JobResult& message, Holder& holder);
  static FromWire<JobResult> from_wire(const Wire& wire);
};

template <>
struct WireFormat<Request> {
  using Wire = bikeofc_msg_Request;
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_Request_desc; }
  static Wire to_wire(const Request& message);
  static FromWire<Request> from_wire(const Wire& wire);
};

template <>
struct WireFormat<Reply> {
  using Wire = bikeofc_msg_Reply;
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_Reply_desc; }
  static Wire to_wire(const Reply& message);
  static FromWire<Reply> from_wire(const Wire& wire);
};

template <>
struct WireFormat<WorkerNotice> {
  using Wire = bikeofc_msg_WorkerNotice;
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_WorkerNotice_desc; }
  static Wire to_wire(const WorkerNotice& message);
  static FromWire<WorkerNotice> from_wire(const Wire& wire);
};

template <>
struct WireFormat<CoordinatorAnnouncement> {
  using Wire = bikeofc_msg_CoordinatorAnnouncement;
  static const dds_topic_descriptor_t* descriptor() {
    return &bikeofc_msg_CoordinatorAnnouncement_desc;
  }
  static Wire to_wire(const CoordinatorAnnouncement& message);
  static FromWire<CoordinatorAnnouncement> from_wire(const Wire& wire);
};

/// `use(wire)` with `message` as its wire type, which lives for the call only (a Holder's
/// sequences, or the message's strings).
template <class Message, class Use>
decltype(auto) with_wire(const Message& message, Use&& use) {
  using Format = WireFormat<Message>;
  if constexpr (requires { typename Format::Holder; }) {
    typename Format::Holder holder;
    Format::to_wire(message, holder);
    return std::forward<Use>(use)(std::as_const(holder.wire));
  } else {
    const typename Format::Wire wire = Format::to_wire(message);
    return std::forward<Use>(use)(wire);
  }
}

}  // namespace bikeofc::protocol::wire
