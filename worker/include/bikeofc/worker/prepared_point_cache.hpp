#pragma once
// The last few sweep points a worker prepared (controller designed): a point has many
// jobs, and preparing it (the DARE solves) costs far more than one trial.

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "bikeofc/core/trial.hpp"

namespace bikeofc::worker {

class PreparedPointCache {
 public:
  explicit PreparedPointCache(std::size_t capacity = 8) : capacity_(capacity) {}

  /// The prepared point of `point_json` (spec::point_to_json text), preparing it on a miss.
  /// Thread-safe; two threads missing the same point at once may both prepare it.
  /// @throws spec::SpecInvalid, nlohmann::json::exception, or what core::prepare_point throws.
  std::shared_ptr<const core::PreparedPoint> get(const std::string& point_json);

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::list<std::pair<std::string, std::shared_ptr<const core::PreparedPoint>>>
      entries_;  // MRU first
};

}  // namespace bikeofc::worker
