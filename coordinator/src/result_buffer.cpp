#include "bikeofc/coordinator/result_buffer.hpp"

#include <algorithm>
#include <exception>
#include <utility>

namespace bikeofc::coordinator {

ResultBuffer::ResultBuffer(ResultSink& sink, double flush_seconds, std::size_t flush_rows)
    : sink_(sink), flush_seconds_(flush_seconds), flush_rows_(flush_rows) {}

void ResultBuffer::add_trials(std::int64_t experiment_id, std::vector<storage::StoredTrial> rows,
                              Clock::time_point now) {
  const std::span<storage::StoredTrial> slots = add_trial_slots(experiment_id, rows.size(), now);
  std::move(rows.begin(), rows.end(), slots.begin());
}

std::span<storage::StoredTrial> ResultBuffer::add_trial_slots(std::int64_t experiment_id,
                                                              std::size_t count,
                                                              Clock::time_point now) {
  if (count == 0) return {};
  if (!oldest_) oldest_ = now;
  waiting_rows_ += count;
  auto [entry, added] = waiting_.try_emplace(experiment_id);
  Waiting& waiting = entry->second;
  if (added) waiting.trials = std::exchange(spare_trials_, {});
  const std::size_t first = waiting.used_trials;
  waiting.used_trials += count;
  if (waiting.trials.size() < waiting.used_trials) waiting.trials.resize(waiting.used_trials);
  return std::span(waiting.trials).subspan(first, count);
}

void ResultBuffer::add_stability(std::int64_t experiment_id,
                                 std::vector<storage::StoredStability> rows,
                                 Clock::time_point now) {
  if (rows.empty()) return;
  if (!oldest_) oldest_ = now;
  waiting_rows_ += rows.size();
  auto& stability = waiting_[experiment_id].stability;
  stability.insert(stability.end(), std::make_move_iterator(rows.begin()),
                   std::make_move_iterator(rows.end()));
}

void ResultBuffer::add_blocks(std::int64_t experiment_id,
                              std::vector<storage::StoredTrialBlock> rows, Clock::time_point now) {
  if (rows.empty()) return;
  if (!oldest_) oldest_ = now;
  waiting_rows_ += rows.size();
  auto& blocks = waiting_[experiment_id].blocks;
  blocks.insert(blocks.end(), std::make_move_iterator(rows.begin()),
                std::make_move_iterator(rows.end()));
}

bool ResultBuffer::due(Clock::time_point now) const {
  if (waiting_rows_ == 0) return false;
  return waiting_rows_ >= flush_rows_ ||
         std::chrono::duration<double>(now - *oldest_).count() >= flush_seconds_;
}

std::vector<FlushResult> ResultBuffer::flush() {
  std::vector<FlushResult> results;
  for (auto& [experiment_id, rows] : waiting_) {
    FlushResult result;
    result.experiment_id = experiment_id;
    result.attempted = static_cast<std::int64_t>(rows.size());
    try {
      if (rows.used_trials > 0) {
        result.stored += sink_.store_trials(std::span(rows.trials).first(rows.used_trials));
      }
      if (!rows.stability.empty()) result.stored += sink_.store_stability(rows.stability);
      if (!rows.blocks.empty()) result.stored += sink_.store_blocks(rows.blocks);
    } catch (const std::exception& error) {
      result.failure = error.what();
    }
    results.push_back(std::move(result));
    // Kept, not freed: the next flush's rows are written over these, strings and all.
    // Growing a fresh vector to a flush's worth of rows every 50 ms cost a sixth of the
    // coordinator's CPU (page faults and moves; bench/fleet_bench, issue 31).
    rows.used_trials = 0;
    if (rows.trials.size() > spare_trials_.size()) spare_trials_ = std::move(rows.trials);
  }
  waiting_.clear();
  waiting_rows_ = 0;
  oldest_.reset();
  return results;
}

std::size_t ResultBuffer::waiting(std::int64_t experiment_id) const {
  auto it = waiting_.find(experiment_id);
  return it == waiting_.end() ? 0 : it->second.size();
}

void ResultBuffer::discard(std::int64_t experiment_id) {
  auto it = waiting_.find(experiment_id);
  if (it == waiting_.end()) return;
  waiting_rows_ -= it->second.size();
  waiting_.erase(it);
  if (waiting_rows_ == 0) oldest_.reset();
}

}  // namespace bikeofc::coordinator
