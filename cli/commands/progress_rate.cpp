#include "progress_rate.hpp"

namespace bikeofc::cli {

void ProgressRate::add(Clock::time_point now, std::int64_t done) {
  if (!initial_) initial_ = done;
  if (done == *initial_) {
    // Still waiting for the first result: the window opens at the last poll before it.
    samples_.assign(1, {now, done});
    return;
  }
  samples_.emplace_back(now, done);
  while (samples_.size() > 2 && now - samples_[1].first > std::chrono::seconds(10))
    samples_.pop_front();
}

std::optional<double> ProgressRate::per_second() const {
  if (samples_.size() < 2) return std::nullopt;
  const double span =
      std::chrono::duration<double>(samples_.back().first - samples_.front().first).count();
  if (span < 1.0) return std::nullopt;
  return static_cast<double>(samples_.back().second - samples_.front().second) / span;
}

std::optional<double> ProgressRate::seconds_left(std::int64_t total) const {
  const auto rate = per_second();
  if (!rate || *rate <= 0) return std::nullopt;
  const std::int64_t done = samples_.back().second;
  return static_cast<double>(total > done ? total - done : 0) / *rate;
}

}  // namespace bikeofc::cli
