#pragma once
// The client side of the request topics (`bikeofc submit`, `status`, `cancel`, `run`):
// sends a Request and waits for the coordinator's Reply with the same request id. It acts
// only when it hears exactly one coordinator of its deployment (coordinator_presence.hpp).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "bikeofc/protocol/coordinator_presence.hpp"
#include "bikeofc/protocol/endpoints.hpp"

namespace bikeofc::protocol {

/// Thrown out of a wait when the interrupt flag (CoordinatorClient::set_interrupt) is set.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

class CoordinatorClient {
 public:
  /// @throws DdsError if the domain cannot be joined.
  explicit CoordinatorClient(const Deployment& deployment);

  /// Waits until a coordinator's request reader and reply writer are matched and its
  /// announcement heard. Returns false on timeout (no coordinator in the deployment).
  /// @throws std::runtime_error naming both when two coordinators serve the deployment.
  bool wait_for_coordinator(std::chrono::milliseconds timeout);

  /// Sends the request (repeated every second until answered: the coordinator answers a
  /// repeated request id without redoing it) and returns the reply.
  /// @throws std::runtime_error if no coordinator answers within `timeout`.
  Reply call(RequestKind kind, std::int64_t experiment_id, const std::string& text,
             std::chrono::milliseconds timeout);

  /// Every wait above checks `flag` (set by a signal handler) at least every 50 ms and throws
  /// Interrupted once it is set, so that Ctrl-C never waits out a timeout. nullptr: never.
  void set_interrupt(const std::atomic<bool>* flag) { interrupt_ = flag; }

 private:
  /// @throws std::runtime_error naming them when more than one coordinator stays live for
  /// longer than a participant lease.
  void refuse_several_coordinators();
  /// Sleeps `duration`; @throws Interrupted if the interrupt flag is set.
  void pause(std::chrono::milliseconds duration) const;

  Deployment deployment_;
  Participant participant_;
  CoordinatorWatch coordinators_;
  Writer<Request> request_writer_;
  Reader<Reply> reply_reader_;
  WaitSet waitset_;
  const std::atomic<bool>* interrupt_ = nullptr;
  bool heard_all_once_ = false;  // the first check waited for every coordinator to be heard
};

}  // namespace bikeofc::protocol
