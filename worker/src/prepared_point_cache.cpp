#include "bikeofc/worker/prepared_point_cache.hpp"

#include <nlohmann/json.hpp>

#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::worker {

std::shared_ptr<const core::PreparedPoint> PreparedPointCache::get(const std::string& point_json) {
  {
    std::lock_guard lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->first == point_json) {
        entries_.splice(entries_.begin(), entries_, it);
        return entries_.front().second;
      }
    }
  }
  // Never trust the network: the point is validated again by point_from_json and by
  // prepare_point before anything is simulated.
  auto prepared = std::make_shared<const core::PreparedPoint>(
      core::prepare_point(spec::point_from_json(nlohmann::json::parse(point_json))));
  std::lock_guard lock(mutex_);
  entries_.emplace_front(point_json, prepared);
  if (entries_.size() > capacity_) entries_.pop_back();
  return prepared;
}

}  // namespace bikeofc::worker
