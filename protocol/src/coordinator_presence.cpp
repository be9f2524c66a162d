#include "bikeofc/protocol/coordinator_presence.hpp"

#include <unistd.h>

#include <ctime>
#include <thread>
#include <tuple>

#include "bikeofc/protocol/process_identity.hpp"

namespace bikeofc::protocol {
namespace {

std::string utc_now_with_microseconds() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto micros =
      std::chrono::duration_cast<std::chrono::microseconds>(now.time_since_epoch()).count() %
      1'000'000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%06lldZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                static_cast<long long>(micros));
  return text;
}

/// The live coordinators other than `self` heard within `listen`.
std::vector<CoordinatorAnnouncement> others_within(CoordinatorWatch& watch,
                                                   const std::string& self_id,
                                                   std::chrono::milliseconds listen) {
  const auto deadline = std::chrono::steady_clock::now() + listen;
  for (;;) {
    std::vector<CoordinatorAnnouncement> others;
    for (auto& coordinator : watch.live()) {
      if (coordinator.coordinator_id != self_id) others.push_back(std::move(coordinator));
    }
    if (std::chrono::steady_clock::now() >= deadline) return others;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool started_before(const CoordinatorAnnouncement& a, const CoordinatorAnnouncement& b) {
  return std::tie(a.started_at, a.coordinator_id) < std::tie(b.started_at, b.coordinator_id);
}

}  // namespace

CoordinatorAnnouncement announcement_of_this_process(const std::string& database_path) {
  CoordinatorAnnouncement self;
  self.host = host_name();
  self.pid = getpid();
  self.coordinator_id =
      "coordinator-" + self.host + "-" + std::to_string(self.pid) + "-" + random_hex(8);
  self.database_path = database_path;
  self.started_at = utc_now_with_microseconds();
  return self;
}

std::string describe(const CoordinatorAnnouncement& coordinator) {
  return "host " + coordinator.host + ", pid " + std::to_string(coordinator.pid) + " (" +
         coordinator.coordinator_id + ", database " + coordinator.database_path + ", started " +
         coordinator.started_at + ")";
}

CoordinatorWatch::CoordinatorWatch(const Participant& participant) : reader_(participant) {}

std::vector<CoordinatorAnnouncement> CoordinatorWatch::live() {
  for (auto& received : reader_.take()) {
    if (!received.alive) {
      live_.erase(received.instance);
    } else if (received.message) {
      live_[received.instance] = std::move(*received.message);
    }
  }
  std::map<std::string, CoordinatorAnnouncement> by_id;
  for (const auto& [instance, coordinator] : live_) by_id[coordinator.coordinator_id] = coordinator;
  std::vector<CoordinatorAnnouncement> list;
  for (auto& [id, coordinator] : by_id) list.push_back(std::move(coordinator));
  return list;
}

CoordinatorPresence::CoordinatorPresence(const Deployment& deployment,
                                         const CoordinatorAnnouncement& self,
                                         std::chrono::milliseconds listen, bool refuse)
    : self_(self), participant_(deployment), watch_(participant_), writer_(participant_) {
  const auto refusal = [&](const CoordinatorAnnouncement& other) {
    return AnotherCoordinatorRunning("another coordinator serves " + deployment.describe() + ": " +
                                     describe(other) +
                                     "; refusing to start a second one (stop it first)");
  };
  if (listen.count() > 0) {
    const auto others = others_within(watch_, self_.coordinator_id, listen);
    if (refuse && !others.empty()) throw refusal(others.front());
  }
  writer_.write(self_);
  if (listen.count() > 0) {
    for (const auto& other : others_within(watch_, self_.coordinator_id, listen)) {
      if (refuse && started_before(other, self_)) throw refusal(other);
    }
  }
}

}  // namespace bikeofc::protocol
