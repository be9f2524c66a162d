#pragma once
// Typed writers and readers of the protocol's topics. Each message type has one topic with
// one QoS, chosen in endpoints.cpp and summarised here:
//
//   topic                  key                 reliability  durability       history
//   bikeofc_worker_status  worker_id           reliable     transient-local  keep-last 1
//   bikeofc_job            worker_id, slot     reliable     transient-local  keep-last 1
//                          (written in the worker's partition, partition_for_worker)
//   bikeofc_job_result     none                reliable     volatile         keep-all
//   bikeofc_request        none                reliable     volatile         keep-all
//   bikeofc_reply          none                reliable     transient-local  keep-last 32
//   bikeofc_worker_notice  none                reliable     transient-local  keep-last 32
//   bikeofc_coordinator    coordinator_id      reliable     transient-local  keep-last 1
//
// Every endpoint is in its deployment's partition "bikeofc/<deployment>" (the job topic in
// "bikeofc/<deployment>/worker/<worker_id>"), and its participant carries the deployment's
// discovery tag (deployment.hpp): processes of other deployments never meet it.
//
// Liveliness is the participant's lease (deploy/cyclonedds-loopback.xml: 1 s): when a
// worker dies its WorkerStatus instance becomes not-alive-no-writers at the coordinator.

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bikeofc/protocol/dds_handles.hpp"
#include "bikeofc/protocol/messages.hpp"

namespace bikeofc::protocol {

/// The partition, within the deployment's (Deployment::partition), of the job topic in which
/// the coordinator writes one worker's jobs, so that only that worker receives them
/// (docs/DDS.md: every reader gets every sample): "worker/<worker_id>".
std::string partition_for_worker(const std::string& worker_id);

/// One sample taken from a reader.
template <class Message>
struct Received {
  std::optional<Message> message;  // absent: an instance-state change, or malformed
  std::string malformed;           // why the sample was dropped; empty when it was fine
  dds_instance_handle_t instance = 0;
  bool alive = true;  // false: the instance's writers are gone or it was disposed
  // The DDS participant that wrote the sample (its instance handle in our participant's
  // discovery data; 0 if unknown): who sent it, whatever the message claims.
  std::uint64_t sender = 0;
};

/// Each endpoint owns its topic entity (Cyclone shares the topic underneath).
template <class Message>
class Writer {
 public:
  /// In the participant's deployment's partition, or in `partition` within it
  /// (Deployment::partition(partition)); never in DDS's default partition.
  explicit Writer(const Participant& participant, const std::string& partition = "");
  /// @throws DdsError if the write fails (e.g. a reliable write blocked too long).
  void write(const Message& message) const;
  /// Unregisters the instance of `message`'s key (keyed topics), freeing its history.
  void unregister(const Message& message) const;
  /// Readers currently matched (publication-matched status).
  std::int32_t matched_readers() const;
  dds_entity_t handle() const { return entity_.handle(); }

 private:
  Entity topic_;  // members are destroyed in reverse order: writer, publisher, topic
  Entity publisher_;
  Entity entity_;
};

template <class Message>
class Reader {
 public:
  explicit Reader(const Participant& participant, const std::string& partition = "");
  /// Takes every available sample, or at most `max_samples`. A sample that fails validation
  /// (wrong protocol version, out-of-range fields) comes back with `malformed` set and no
  /// message.
  std::vector<Received<Message>> take(
      std::size_t max_samples = std::numeric_limits<std::size_t>::max()) const;
  std::int32_t matched_writers() const;
  /// The DDS participants (as Received::sender identifies them) that have a writer matched
  /// with this reader now: who is still there, whatever the instance states say.
  std::set<std::uint64_t> matched_participants() const;
  dds_entity_t handle() const { return entity_.handle(); }

 private:
  std::uint64_t sender_of(dds_instance_handle_t publication) const;

  Entity topic_;
  Entity subscriber_;
  Entity entity_;
  // publication handle -> participant handle, filled as writers are first heard from
  mutable std::map<dds_instance_handle_t, std::uint64_t> senders_;
};

}  // namespace bikeofc::protocol
