#include "bikeofc/coordinator/worker_roster.hpp"

#include <algorithm>

namespace bikeofc::coordinator {

const char* to_string(StatusDecision decision) {
  switch (decision) {
    case StatusDecision::join:
      return "join";
    case StatusDecision::update:
      return "update";
    case StatusDecision::leave:
      return "leave";
    case StatusDecision::foreign:
      return "worker status from another participant";
    case StatusDecision::too_many_ids:
      return "worker ids over the participant's cap";
    case StatusDecision::unknown_sender:
      return "worker status from an unknown participant";
  }
  return "?";
}

StatusDecision WorkerRoster::on_status(const std::string& worker_id, std::uint64_t sender,
                                       bool stopping) {
  if (sender == 0) return StatusDecision::unknown_sender;
  if (auto known = owner_.find(worker_id); known != owner_.end()) {
    if (known->second != sender) return StatusDecision::foreign;
    return stopping ? StatusDecision::leave : StatusDecision::update;
  }
  if (stopping) return StatusDecision::leave;  // of a worker never admitted: nothing to do
  std::set<std::string>& ids = ids_of_[sender];
  if (ids.size() >= static_cast<std::size_t>(std::max(limits_.max_ids_per_participant, 0))) {
    if (ids.empty()) ids_of_.erase(sender);
    return StatusDecision::too_many_ids;
  }
  ids.insert(worker_id);
  owner_[worker_id] = sender;
  return StatusDecision::join;
}

void WorkerRoster::remove(const std::string& worker_id) {
  auto known = owner_.find(worker_id);
  if (known == owner_.end()) return;
  auto ids = ids_of_.find(known->second);
  if (ids != ids_of_.end()) {
    ids->second.erase(worker_id);
    if (ids->second.empty()) ids_of_.erase(ids);
  }
  owner_.erase(known);
}

std::vector<std::string> WorkerRoster::departed(const std::set<std::uint64_t>& live_senders) const {
  std::vector<std::string> gone;
  for (const auto& [worker_id, sender] : owner_) {
    if (!live_senders.contains(sender)) gone.push_back(worker_id);
  }
  return gone;
}

std::int32_t WorkerRoster::usable_slots(std::int32_t announced) const {
  return std::clamp(announced, std::int32_t{0}, limits_.max_slots_per_worker);
}

}  // namespace bikeofc::coordinator
