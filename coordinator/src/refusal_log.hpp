#pragma once
// Counts refused messages by reason and logs the first few of each, then every 1000th:
// a flood of forged results must not flood the log.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "coordinator_log.hpp"

namespace bikeofc::coordinator {

class RefusalLog {
 public:
  void refused(const std::string& reason, const std::string& detail) {
    const std::int64_t count = ++counts_[reason];
    if (count <= 10 || count % 1000 == 0) {
      log("refused (" + reason + ", " + std::to_string(count) + " so far): " + detail);
    }
  }
  /// Reason -> count, as status answers it.
  nlohmann::json summary() const { return nlohmann::json(counts_); }
  std::int64_t total() const {
    std::int64_t total = 0;
    for (const auto& [reason, count] : counts_) total += count;
    return total;
  }

 private:
  std::map<std::string, std::int64_t> counts_;
};

}  // namespace bikeofc::coordinator
