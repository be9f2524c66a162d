#pragma once
// The check that a trial row's point exists, once per point and batch. trial_rows has no
// foreign keys (schemas/results.sql, version 13): SQLite's check of each row's point and
// provenance took 15% of a stored row's coordinator CPU (bench/fleet_bench, README "What
// bounds a coordinator"). The store asks once for each point a batch names instead, in the
// batch's transaction, and a point's deletion deletes its trials (the points_delete_trials
// trigger), as the foreign key's ON DELETE CASCADE did.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

class KnownTrialPoints {
 public:
  explicit KnownTrialPoints(Connection& db) : db_(db) {}
  /// @throws std::runtime_error naming `row` (as `row_name` does) when its experiment has no
  /// such point; the caller's transaction then stores nothing of the batch.
  template <class NameRow>
  void require(const StoredTrial& row, NameRow name_row) {
    const std::pair<std::int64_t, std::int64_t> key{row.experiment_id, row.point};
    if (!known_.empty() && known_.back() == key) return;
    for (const auto& known : known_) {
      if (known == key) return;
    }
    auto select = db_.cached("SELECT 1 FROM points WHERE experiment_id = ? AND point = ?");
    select->bind(1, key.first);
    select->bind(2, key.second);
    if (!select->step()) {
      throw std::runtime_error("cannot store " + name_row(row) +
                               ": no such point (unknown experiment or point); nothing of the "
                               "batch stored");
    }
    known_.push_back(key);
  }

 private:
  Connection& db_;
  std::vector<std::pair<std::int64_t, std::int64_t>> known_;  // checked in this batch
};

}  // namespace bikeofc::storage::detail
