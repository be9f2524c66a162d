#pragma once
// The trial_blocks table (schemas/results.sql, version 12): the summary blocks of a
// "store": "summary" experiment (core/trial_summary.hpp). The storing path (insert) holds
// its batch's transaction itself, as the trial rows' does.

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

class TrialBlockTable {
 public:
  TrialBlockTable(Connection& db, std::int64_t schema_version)
      : db_(db), schema_version_(schema_version) {}
  /// ResultStore::insert_trial_blocks.
  std::int64_t insert(std::span<const StoredTrialBlock> rows);
  /// ResultStore::trial_blocks.
  std::vector<StoredTrialBlock> read(std::int64_t experiment_id, std::optional<std::int64_t> point);
  /// (point, trial) of every trial of the stored blocks of the points in
  /// [point_begin, point_end), sorted; none in a file older than the table.
  std::vector<std::pair<std::int64_t, std::int64_t>> trial_keys(std::int64_t experiment_id,
                                                                std::int64_t point_begin,
                                                                std::int64_t point_end);

 private:
  Connection& db_;
  std::int64_t schema_version_;
};

}  // namespace bikeofc::storage::detail
