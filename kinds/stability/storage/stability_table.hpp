#pragma once
// The stability table (schemas/results.sql): one analysis per point of a stability or
// boundary experiment, DiscreteStability's and ContinuousStability's field lists
// (core/point_stability.hpp) after their key. The storing path (insert) holds its batch's
// transaction itself (result_row_inserts.hpp).

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

class StabilityTable {
 public:
  explicit StabilityTable(Connection& db) : db_(db) {}
  /// The SQL count of a failed analysis (of failed_jobs f) stored since: its point's row.
  static std::string failed_job_stored_sql();
  /// ResultStore::insert_stability.
  std::int64_t insert(std::span<const StoredStability> rows);
  /// ResultStore::point_stabilities: every point, with its analysis once stored.
  std::vector<PointStabilityRow> points(std::int64_t experiment_id);
  /// ResultStore::stored_analyses.
  std::vector<std::pair<std::int64_t, core::PointStability>> analyses(std::int64_t experiment_id);
  /// ResultStore::analysed_points.
  std::vector<std::int64_t> analysed_points(std::int64_t experiment_id, std::int64_t point_begin,
                                            std::int64_t point_end);

 private:
  Connection& db_;
};

}  // namespace bikeofc::storage::detail
