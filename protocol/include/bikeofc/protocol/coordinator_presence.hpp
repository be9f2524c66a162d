#pragma once
// One coordinator per deployment. A coordinator makes itself known on its deployment with a
// CoordinatorAnnouncement for as long as it lives (CoordinatorPresence), and refuses to
// start while another one is live; a client refuses to act when it hears two
// (CoordinatorClient, through CoordinatorWatch).
//
// Starting, in two phases of `listen` each (default presence_listen):
//   1. listen without announcing: any live coordinator of the deployment means this one
//      refuses (AnotherCoordinatorRunning, naming the other's host and pid);
//   2. announce, and listen again: of two coordinators that started within one phase of
//      each other (both saw nothing in phase 1), the one that started later (started_at,
//      then coordinator_id: both compare the same two values, whatever their clocks) refuses.
// A coordinator past phase 2 never refuses: a live announcement means it serves.

#include <chrono>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "bikeofc/protocol/endpoints.hpp"

namespace bikeofc::protocol {

/// How long each phase listens: discovery and the first samples take 7 to 38 ms and up to
/// 200 ms on loopback and a LAN, about 0.4 s more with DDS Security (docs/DDS.md); twice
/// the worst of that, rounded up.
inline constexpr std::chrono::milliseconds presence_listen{1000};

/// This process as a coordinator announces itself: a fresh coordinator_id
/// ("coordinator-<host>-<pid>-<random hex>"), host, pid, the database path and now.
CoordinatorAnnouncement announcement_of_this_process(const std::string& database_path);

/// "host coord1, pid 4242 (coordinator-coord1-4242-1a2b3c4d, database /var/lib/bikeofc/lab-a.db,
/// started 2026-12-15T20:00:00.123456Z)".
std::string describe(const CoordinatorAnnouncement& coordinator);

/// The live coordinators of a deployment as a reader of their announcements hears them.
class CoordinatorWatch {
 public:
  explicit CoordinatorWatch(const Participant& participant);
  /// Takes what arrived, then returns every live coordinator heard, in coordinator_id order.
  std::vector<CoordinatorAnnouncement> live();
  std::int32_t matched_writers() const { return reader_.matched_writers(); }

 private:
  Reader<CoordinatorAnnouncement> reader_;
  std::map<dds_instance_handle_t, CoordinatorAnnouncement> live_;
};

/// Thrown when another coordinator of the deployment is live.
class AnotherCoordinatorRunning : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A coordinator's presence on its deployment, for the coordinator's lifetime (it owns a
/// participant of its own). Leaving (destruction) ends the announcement at once.
class CoordinatorPresence {
 public:
  /// Runs the two phases above, which take 2 x `listen`. With `refuse` false (testing only)
  /// it announces without ever refusing, to test what clients do facing two coordinators.
  /// @throws AnotherCoordinatorRunning naming the other's host and pid.
  CoordinatorPresence(const Deployment& deployment, const CoordinatorAnnouncement& self,
                      std::chrono::milliseconds listen = presence_listen, bool refuse = true);
  const CoordinatorAnnouncement& self() const { return self_; }

 private:
  CoordinatorAnnouncement self_;
  Participant participant_;
  CoordinatorWatch watch_;
  Writer<CoordinatorAnnouncement> writer_;
};

}  // namespace bikeofc::protocol
