#pragma once
// Results on their way to the database: accepted rows wait here and are written in
// batches (one transaction per experiment and flush), at least every `flush_seconds` and
// whenever `flush_rows` are waiting. A flush that fails (disk full, I/O error) loses no
// stored row: the batch rolls back whole in the store, the waiting rows of that
// experiment are dropped here (they were never stored, so resuming recomputes them) and
// the failure is returned for the caller to fail the experiment. No DDS, no SQLite: the
// store is behind ResultSink, so tests can make it fail.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::coordinator {

/// Where flushed rows go. Each call is one transaction: all rows or none.
class ResultSink {
 public:
  virtual ~ResultSink() = default;
  /// Returns the rows newly stored (a row already stored is not counted). @throws on failure.
  virtual std::int64_t store_trials(std::span<const storage::StoredTrial> rows) = 0;
  virtual std::int64_t store_stability(std::span<const storage::StoredStability> rows) = 0;
  /// Summary blocks; returns the trials of the blocks newly stored (their results).
  virtual std::int64_t store_blocks(std::span<const storage::StoredTrialBlock> rows) = 0;
};

/// The outcome of flushing one experiment's rows.
struct FlushResult {
  std::int64_t experiment_id = 0;
  std::int64_t stored = 0;             // results newly stored (a block's: its trials)
  std::int64_t attempted = 0;          // rows handed to the store
  std::optional<std::string> failure;  // why the store refused them (the rows are dropped)
};

class ResultBuffer {
 public:
  using Clock = std::chrono::steady_clock;
  ResultBuffer(ResultSink& sink, double flush_seconds, std::size_t flush_rows);

  void add_trials(std::int64_t experiment_id, std::vector<storage::StoredTrial> rows,
                  Clock::time_point now);
  /// `count` waiting trial rows of an experiment for the caller to fill in, every field:
  /// rows of earlier flushes, reused, so that their strings keep their memory (a row's three
  /// provenance strings cost three allocations and frees when made anew, some 8% of a stored
  /// row's CPU: bench/fleet_bench, issue 31). Valid until the next call on the buffer.
  std::span<storage::StoredTrial> add_trial_slots(std::int64_t experiment_id, std::size_t count,
                                                  Clock::time_point now);
  void add_stability(std::int64_t experiment_id, std::vector<storage::StoredStability> rows,
                     Clock::time_point now);
  void add_blocks(std::int64_t experiment_id, std::vector<storage::StoredTrialBlock> rows,
                  Clock::time_point now);
  /// True when the oldest waiting row is flush_seconds old or flush_rows are waiting.
  bool due(Clock::time_point now) const;
  /// Writes every waiting row, experiment by experiment.
  std::vector<FlushResult> flush();
  /// Rows of one experiment waiting (not yet stored).
  std::size_t waiting(std::int64_t experiment_id) const;
  std::size_t waiting() const { return waiting_rows_; }
  /// Drops the waiting rows of an experiment (cancelled or failed).
  void discard(std::int64_t experiment_id);

 private:
  struct Waiting {
    std::vector<storage::StoredTrial> trials;  // the first used_trials wait; the rest are spare
    std::size_t used_trials = 0;
    std::vector<storage::StoredStability> stability;
    std::vector<storage::StoredTrialBlock> blocks;
    std::size_t size() const { return used_trials + stability.size() + blocks.size(); }
  };
  ResultSink& sink_;
  double flush_seconds_;
  std::size_t flush_rows_;
  std::map<std::int64_t, Waiting> waiting_;
  std::vector<storage::StoredTrial> spare_trials_;  // the last flush's rows, to be reused
  std::size_t waiting_rows_ = 0;
  std::optional<Clock::time_point> oldest_;
};

}  // namespace bikeofc::coordinator
