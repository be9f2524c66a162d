#include "bikeofc/protocol/coordinator_client.hpp"

#include <stdexcept>
#include <thread>

#include "bikeofc/protocol/process_identity.hpp"

namespace bikeofc::protocol {

CoordinatorClient::CoordinatorClient(const Deployment& deployment)
    : deployment_(deployment),
      participant_(deployment),
      coordinators_(participant_),
      request_writer_(participant_),
      reply_reader_(participant_),
      waitset_(participant_) {
  waitset_.attach_reader(reply_reader_.handle());
}

void CoordinatorClient::pause(std::chrono::milliseconds duration) const {
  if (interrupt_ && interrupt_->load()) throw Interrupted();
  std::this_thread::sleep_for(duration);
  if (interrupt_ && interrupt_->load()) throw Interrupted();
}

bool CoordinatorClient::wait_for_coordinator(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (request_writer_.matched_readers() == 0 || reply_reader_.matched_writers() == 0 ||
         coordinators_.live().empty()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    pause(std::chrono::milliseconds(5));
  }
  refuse_several_coordinators();
  return true;
}

void CoordinatorClient::refuse_several_coordinators() {
  // The first time, give the other coordinators, discovered along with the first one, time
  // to be heard: first samples can take 200 ms after discovery (docs/DDS.md).
  if (!heard_all_once_) {
    for (int i = 0; i < 6; ++i) pause(std::chrono::milliseconds(50));
    heard_all_once_ = true;
  }
  // Each coordinator has one request reader: more of them matched than announcements
  // heard means an announcement is still on its way.
  const auto announced = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
  auto live = coordinators_.live();
  while (static_cast<std::size_t>(request_writer_.matched_readers()) > live.size() &&
         std::chrono::steady_clock::now() < announced) {
    pause(std::chrono::milliseconds(10));
    live = coordinators_.live();
  }
  // Two for longer than a lease: a coordinator killed a moment ago and its successor
  // overlap here until the dead one's lease ends (shipped: 1 s on loopback, 2 s across
  // hosts); two live ones stay.
  const auto lease_over = std::chrono::steady_clock::now() + std::chrono::milliseconds(2500);
  while (live.size() > 1 && std::chrono::steady_clock::now() < lease_over) {
    pause(std::chrono::milliseconds(50));
    live = coordinators_.live();
  }
  if (live.size() <= 1) return;
  std::string names;
  for (const auto& coordinator : live) names += "\n  " + describe(coordinator);
  throw std::runtime_error(
      std::to_string(live.size()) + " coordinators serve " + deployment_.describe() + ":" + names +
      "\nrefusing to act (which one would answer is random): stop all but one of them");
}

Reply CoordinatorClient::call(RequestKind kind, std::int64_t experiment_id, const std::string& text,
                              std::chrono::milliseconds timeout) {
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + timeout;
  const auto remaining = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(deadline -
                                                                 std::chrono::steady_clock::now());
  };
  if (!wait_for_coordinator(remaining())) {
    throw std::runtime_error(
        "no coordinator found in " + deployment_.describe() + " within " +
        std::to_string(timeout.count() / 1000.0).substr(0, 4) +
        " s (is bikeofc-coordinator running there, with the same deployment and CYCLONEDDS_URI?)");
  }
  Request request;
  request.request_id = process_name() + "-" + random_hex(16);
  request.client = process_name();
  request.kind = kind;
  request.experiment_id = experiment_id;
  request.text = text;
  auto next_send = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::chrono::steady_clock::now() >= next_send) {
      request_writer_.write(request);
      next_send = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    }
    if (interrupt_ && interrupt_->load()) throw Interrupted();
    waitset_.wait(DDS_MSECS(50));
    for (auto& received : reply_reader_.take()) {
      if (received.message && received.message->request_id == request.request_id)
        return *received.message;
    }
  }
  throw std::runtime_error("no reply from the coordinator of " + deployment_.describe());
}

}  // namespace bikeofc::protocol
