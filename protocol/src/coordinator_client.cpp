#include "bikeofc/protocol/coordinator_client.hpp"

#include <stdexcept>
#include <thread>

#include "bikeofc/protocol/process_identity.hpp"

namespace bikeofc::protocol {

CoordinatorClient::CoordinatorClient(dds_domainid_t domain)
    : domain_(domain),
      participant_(domain),
      request_writer_(participant_),
      reply_reader_(participant_),
      waitset_(participant_) {
  waitset_.attach_reader(reply_reader_.handle());
}

bool CoordinatorClient::wait_for_coordinator(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (request_writer_.matched_readers() == 0 || reply_reader_.matched_writers() == 0) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

Reply CoordinatorClient::call(RequestKind kind, std::int64_t experiment_id, const std::string& text,
                              std::chrono::milliseconds timeout) {
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + timeout;
  const auto remaining = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  };
  if (!wait_for_coordinator(remaining())) {
    throw std::runtime_error("no coordinator found on DDS domain " + std::to_string(domain_) + " within " +
                             std::to_string(timeout.count() / 1000.0).substr(0, 4) +
                             " s (is bikeofc-coordinator running there, with the same CYCLONEDDS_URI?)");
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
    waitset_.wait(DDS_MSECS(50));
    for (auto& received : reply_reader_.take()) {
      if (received.message && received.message->request_id == request.request_id) return *received.message;
    }
  }
  throw std::runtime_error("no reply from the coordinator on DDS domain " + std::to_string(domain_));
}

}  // namespace bikeofc::protocol
