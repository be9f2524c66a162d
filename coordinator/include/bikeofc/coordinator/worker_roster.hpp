#pragma once
// Who the coordinator's workers are, decided from WorkerStatus samples and the DDS
// participant that wrote each one, trusting nothing a sample claims about itself: the plain
// part (no DDS) of a control plane that stays correct without DDS Security, where any
// participant on the domain can write any topic (deploy/README.md, "What an outsider can
// do").
//
// - A worker id belongs to the participant that first announced it. A status of that id
//   from any other participant (a forged "stopping" included) is refused and changes
//   nothing.
// - One participant holds at most `max_ids_per_participant` worker ids (a bikeofc worker
//   holds one): a flood of invented ids costs the coordinator a few records, not a job
//   writer each.
// - A worker is gone when it says so from its own participant, or when its participant no
//   longer has a matched status writer (it left, or its lease expired). A sample's instance
//   state is no evidence: any writer of the same key can dispose the instance.
// - A worker's usable slots are capped at `max_slots_per_worker`.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace bikeofc::coordinator {

struct WorkerLimits {
  int max_ids_per_participant = 1;
  std::int32_t max_slots_per_worker = 1024;
};

enum class StatusDecision {
  join,           // a new worker id, now owned by its sender
  update,         // a known worker, from its own participant
  leave,          // "stopping", from its own participant
  foreign,        // a known worker id, from another participant: refused
  too_many_ids,   // a new id from a participant at its cap: refused
  unknown_sender  // no participant known for the sample (its writer already gone): ignored
};
const char* to_string(StatusDecision decision);

class WorkerRoster {
 public:
  explicit WorkerRoster(WorkerLimits limits) : limits_(limits) {}

  /// Decides what a status of `worker_id` from `sender` means and records a join (a
  /// "stopping" of an unknown id is not one: it comes back as unknown_sender when the
  /// sender is unknown, else as leave with nothing recorded).
  StatusDecision on_status(const std::string& worker_id, std::uint64_t sender, bool stopping);
  /// Forgets a worker (it left, or it could not be admitted): its id is free again.
  void remove(const std::string& worker_id);
  bool contains(const std::string& worker_id) const { return owner_.contains(worker_id); }
  /// The workers whose participant is not in `live_senders` (the participants with a
  /// matched status writer): gone, though no sample said so.
  std::vector<std::string> departed(const std::set<std::uint64_t>& live_senders) const;
  /// The slots the coordinator uses of those a worker announces.
  std::int32_t usable_slots(std::int32_t announced) const;
  const WorkerLimits& limits() const { return limits_; }

 private:
  WorkerLimits limits_;
  std::map<std::string, std::uint64_t> owner_;             // worker id -> participant
  std::map<std::uint64_t, std::set<std::string>> ids_of_;  // participant -> worker ids
};

}  // namespace bikeofc::coordinator
