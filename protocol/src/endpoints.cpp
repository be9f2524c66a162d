#include "bikeofc/protocol/endpoints.hpp"

#include <algorithm>
#include <array>

#include "wire_format.hpp"

namespace bikeofc::protocol {

static_assert(protocol_version == bikeofc_msg_PROTOCOL_VERSION,
              "messages.hpp and schemas/bikeofc.idl disagree on the protocol version");

std::string partition_for_worker(const std::string& worker_id) { return "worker/" + worker_id; }

namespace {

using wire::WireFormat;

// Each message's topic: its name and QoS (summarised in endpoints.hpp).
template <class Message>
struct Topic;

template <>
struct Topic<WorkerStatus> {
  static constexpr const char* name = "bikeofc_worker_status";
  static void qos(Qos& qos) { qos.reliable().transient_local().keep_last(1); }
};

template <>
struct Topic<JobAssignment> {
  static constexpr const char* name = "bikeofc_job";
  // Keep-last 1 per (worker, slot) loses nothing: a slot's next job is written only after
  // the previous job's result arrived. Transient-local covers a reader not yet matched.
  static void qos(Qos& qos) { qos.reliable().transient_local().keep_last(1); }
};

template <>
struct Topic<JobResult> {
  static constexpr const char* name = "bikeofc_job_result";
  static void qos(Qos& qos) { qos.reliable(DDS_SECS(1)).volatile_durability().keep_all(); }
};

template <>
struct Topic<Request> {
  static constexpr const char* name = "bikeofc_request";
  static void qos(Qos& qos) { qos.reliable().volatile_durability().keep_all(); }
};

template <>
struct Topic<Reply> {
  static constexpr const char* name = "bikeofc_reply";
  // Transient-local with a short history: a client whose reader matched a moment after
  // the coordinator replied still gets its reply.
  static void qos(Qos& qos) { qos.reliable().transient_local().keep_last(32); }
};

template <>
struct Topic<WorkerNotice> {
  static constexpr const char* name = "bikeofc_worker_notice";
  static void qos(Qos& qos) { qos.reliable().transient_local().keep_last(32); }
};

template <>
struct Topic<CoordinatorAnnouncement> {
  static constexpr const char* name = "bikeofc_coordinator";
  // Transient-local: a coordinator or client that starts later still hears of every live
  // coordinator; the instance ends with its writer (the participant's lease).
  static void qos(Qos& qos) { qos.reliable().transient_local().keep_last(1); }
};

template <class Message>
Entity create_topic(const Participant& participant) {
  return Entity(check_dds(dds_create_topic(participant.handle(), WireFormat<Message>::descriptor(),
                                           Topic<Message>::name, nullptr, nullptr),
                          "dds_create_topic"));
}

// Writing and unregistering read the wire type only during the call.
template <class Message>
dds_return_t write_message(dds_entity_t writer, const Message& message, bool unregister) {
  return wire::with_wire(message, [&](const auto& wire) {
    return unregister ? dds_unregister_instance(writer, &wire) : dds_write(writer, &wire);
  });
}

// The parent of a writer or reader: a publisher or subscriber in the deployment's
// partition, or in `partition` within it (DDS sets partitions on those, not on the
// endpoints), kept alive in `holder`. Nothing is in DDS's default partition.
dds_entity_t partition_parent(const Participant& participant, const std::string& partition,
                              dds_entity_t (*create)(dds_entity_t, const dds_qos_t*,
                                                     const dds_listener_t*),
                              const char* what, Entity& holder) {
  Qos qos;
  qos.partition(participant.deployment().partition(partition));
  holder = Entity(check_dds(create(participant.handle(), qos.get(), nullptr), what));
  return holder.handle();
}

}  // namespace

template <class Message>
Writer<Message>::Writer(const Participant& participant, const std::string& partition)
    : topic_(create_topic<Message>(participant)) {
  const dds_entity_t parent = partition_parent(participant, partition, dds_create_publisher,
                                               "dds_create_publisher", publisher_);
  Qos qos;
  Topic<Message>::qos(qos);
  entity_ = Entity(check_dds(dds_create_writer(parent, topic_.handle(), qos.get(), nullptr),
                             "dds_create_writer"));
}

template <class Message>
void Writer<Message>::write(const Message& message) const {
  check_dds(write_message(entity_.handle(), message, false), Topic<Message>::name);
}

template <class Message>
void Writer<Message>::unregister(const Message& message) const {
  // An instance never written cannot be unregistered; that is not an error here.
  (void)write_message(entity_.handle(), message, true);
}

template <class Message>
std::int32_t Writer<Message>::matched_readers() const {
  dds_publication_matched_status_t status{};
  check_dds(dds_get_publication_matched_status(entity_.handle(), &status),
            "dds_get_publication_matched_status");
  return static_cast<std::int32_t>(status.current_count);
}

template <class Message>
Reader<Message>::Reader(const Participant& participant, const std::string& partition)
    : topic_(create_topic<Message>(participant)) {
  const dds_entity_t parent = partition_parent(participant, partition, dds_create_subscriber,
                                               "dds_create_subscriber", subscriber_);
  Qos qos;
  Topic<Message>::qos(qos);
  entity_ = Entity(check_dds(dds_create_reader(parent, topic_.handle(), qos.get(), nullptr),
                             "dds_create_reader"));
}

template <class Message>
std::vector<Received<Message>> Reader<Message>::take(std::size_t max_samples) const {
  using Wire = typename WireFormat<Message>::Wire;
  constexpr std::size_t batch = 64;
  std::vector<Received<Message>> received;
  while (received.size() < max_samples) {
    std::array<void*, batch> samples{};  // null: Cyclone lends its buffers
    std::array<dds_sample_info_t, batch> infos{};
    const std::size_t want = std::min(batch, max_samples - received.size());
    const dds_return_t count =
        dds_take(entity_.handle(), samples.data(), infos.data(), want, static_cast<uint32_t>(want));
    if (count <= 0) break;
    for (dds_return_t i = 0; i < count; ++i) {
      Received<Message> r;
      r.instance = infos[i].instance_handle;
      r.alive = infos[i].instance_state == DDS_IST_ALIVE;
      r.sender = sender_of(infos[i].publication_handle);
      if (infos[i].valid_data) {
        auto message = WireFormat<Message>::from_wire(*static_cast<const Wire*>(samples[i]));
        if (message)
          r.message = std::move(*message);
        else  // never empty: a sample without a message or a reason is an instance's change
          r.malformed = message.refusal().why.empty() ? "invalid message" : message.refusal().why;
      }
      received.push_back(std::move(r));
    }
    dds_return_loan(entity_.handle(), samples.data(), count);
    if (static_cast<std::size_t>(count) < want) break;
  }
  return received;
}

template <class Message>
std::uint64_t Reader<Message>::sender_of(dds_instance_handle_t publication) const {
  if (publication == 0) return 0;
  if (auto known = senders_.find(publication); known != senders_.end()) return known->second;
  dds_builtintopic_endpoint_t* endpoint =
      dds_get_matched_publication_data(entity_.handle(), publication);
  if (endpoint == nullptr) return 0;  // the writer is already gone: unknown, never trusted
  const std::uint64_t participant = endpoint->participant_instance_handle;
  dds_builtintopic_free_endpoint(endpoint);
  if (senders_.size() > 4096) senders_.clear();  // writers come and go; stay bounded
  senders_[publication] = participant;
  return participant;
}

template <class Message>
std::int32_t Reader<Message>::matched_writers() const {
  dds_subscription_matched_status_t status{};
  check_dds(dds_get_subscription_matched_status(entity_.handle(), &status),
            "dds_get_subscription_matched_status");
  return static_cast<std::int32_t>(status.current_count);
}

template <class Message>
std::set<std::uint64_t> Reader<Message>::matched_participants() const {
  std::vector<dds_instance_handle_t> publications(64);
  for (;;) {
    const dds_return_t count = check_dds(
        dds_get_matched_publications(entity_.handle(), publications.data(), publications.size()),
        "dds_get_matched_publications");
    const auto matched = static_cast<std::size_t>(count);
    if (matched <= publications.size()) {
      publications.resize(matched);
      break;
    }
    publications.resize(matched);  // more writers than room: ask again
  }
  std::set<std::uint64_t> participants;
  for (const dds_instance_handle_t publication : publications) {
    if (const std::uint64_t participant = sender_of(publication); participant != 0)
      participants.insert(participant);
  }
  return participants;
}

template class Writer<WorkerStatus>;
template class Writer<JobAssignment>;
template class Writer<JobResult>;
template class Writer<Request>;
template class Writer<Reply>;
template class Writer<WorkerNotice>;
template class Writer<CoordinatorAnnouncement>;
template class Reader<WorkerStatus>;
template class Reader<JobAssignment>;
template class Reader<JobResult>;
template class Reader<Request>;
template class Reader<Reply>;
template class Reader<WorkerNotice>;
template class Reader<CoordinatorAnnouncement>;

}  // namespace bikeofc::protocol
