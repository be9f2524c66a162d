#pragma once
// The rate behind `bikeofc run`'s ETA: results per second measured while results arrive.
// Counting from the start would fold the services' start (DDS discovery, the first jobs'
// set-up) into the rate: a run of 63 s first showed an ETA of 3.9 min. So the window opens
// at the first result, and no rate is given before a second of results has been measured.

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

namespace bikeofc::cli {

class ProgressRate {
 public:
  using Clock = std::chrono::steady_clock;

  /// Records that `done` results were stored at `now` (done never decreases).
  void add(Clock::time_point now, std::int64_t done);
  /// Results per second over the last ~10 s since the first result; nullopt before results
  /// have arrived over at least a second.
  std::optional<double> per_second() const;
  /// Seconds until `total` at per_second(); nullopt when there is no rate yet.
  std::optional<double> seconds_left(std::int64_t total) const;

 private:
  std::optional<std::int64_t> initial_;                             // done at the first sample
  std::deque<std::pair<Clock::time_point, std::int64_t>> samples_;  // since the first result
};

}  // namespace bikeofc::cli
