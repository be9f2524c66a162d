#include "point_trials.hpp"

#include <algorithm>
#include <atomic>
#include <span>
#include <thread>

#include "bikeofc/core/batched_trials.hpp"

namespace bikeofc::cli {
namespace {

// Trials per call of run_trials: a multiple of every lane width (as a worker batches them),
// small enough that two threads share a few hundred trials evenly.
constexpr std::int64_t kBatch = 64;

}  // namespace

std::vector<core::TrialResult> run_point_trials(const core::PreparedPoint& point,
                                                std::uint64_t seed, std::uint64_t point_index,
                                                std::int64_t count, int threads) {
  const auto n = static_cast<std::size_t>(count);
  std::vector<core::TrialResult> results(n);
  std::vector<core::TrialKey> keys(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = {seed, point_index, static_cast<std::uint64_t>(i)};
  std::atomic<std::int64_t> next{0};
  auto work = [&] {
    for (std::int64_t first = next.fetch_add(kBatch); first < count;
         first = next.fetch_add(kBatch)) {
      const auto begin = static_cast<std::size_t>(first);
      const auto size = static_cast<std::size_t>(std::min(kBatch, count - first));
      core::run_trials(point, std::span(keys).subspan(begin, size),
                       std::span(results).subspan(begin, size));
    }
  };
  const auto used =
      static_cast<int>(std::min<std::int64_t>(threads, (count + kBatch - 1) / kBatch));
  std::vector<std::thread> pool;
  for (int t = 1; t < used; ++t) pool.emplace_back(work);
  work();
  for (auto& thread : pool) thread.join();
  return results;
}

}  // namespace bikeofc::cli
