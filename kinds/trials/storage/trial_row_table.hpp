#pragma once
// The trial_rows table and its `trials` view (schemas/results.sql, version 13): a trials
// experiment's rows, TrialResult's field list (core/trial_result.hpp) after their key, with
// their provenance in the provenance table. The storing path (insert) holds its batch's
// transaction itself (result_row_inserts.hpp).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

class TrialRowTable {
 public:
  TrialRowTable(Connection& db, std::int64_t schema_version)
      : db_(db), schema_version_(schema_version) {}
  /// The SQL count of a failed job's trials (of failed_jobs f) stored since: those in its range.
  static std::string failed_job_stored_sql();
  /// ResultStore::insert_trials.
  std::int64_t insert(std::span<const StoredTrial> trials);
  /// ResultStore::trials.
  std::vector<StoredTrial> read(std::int64_t experiment_id, std::optional<std::int64_t> point);
  /// (point, trial) of the stored trials of the points in [point_begin, point_end), sorted.
  std::vector<std::pair<std::int64_t, std::int64_t>> keys(std::int64_t experiment_id,
                                                          std::int64_t point_begin,
                                                          std::int64_t point_end);
  /// ResultStore::trial_outcomes and trial_outcomes_after.
  std::vector<TrialOutcomeKey> outcomes(std::int64_t experiment_id);
  std::vector<TrialOutcomeKey> outcomes_after(std::int64_t experiment_id, std::int64_t* after);

 private:
  // The table of trial rows in the file (with its rowids, without provenance columns).
  std::string table() const;

  Connection& db_;
  std::int64_t schema_version_;
};

}  // namespace bikeofc::storage::detail
