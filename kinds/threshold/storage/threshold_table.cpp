// The thresholds table (threshold_table.hpp).

#include "threshold/storage/threshold_table.hpp"

#include <string>

#include "record_columns.hpp"
#include "store_support.hpp"

namespace bikeofc::storage::detail {

void ThresholdTable::store(std::span<const StoredThreshold> rows) {
  static const std::string sql = "INSERT OR REPLACE INTO thresholds (" +
                                 column_list<StoredThreshold>() + ") VALUES (" +
                                 placeholders(core::field_count<StoredThreshold>) + ")";
  auto insert = db_.cached(sql);
  insert_rows(*insert, rows);
}

std::vector<StoredThreshold> ThresholdTable::read(std::int64_t experiment_id) {
  static const std::string sql = "SELECT " + column_list<StoredThreshold>() +
                                 " FROM thresholds WHERE experiment_id = ? "
                                 "ORDER BY grid_point, CASE edge WHEN 'upper' THEN 1 ELSE 0 END";
  auto select = db_.cached(sql);
  select->bind(1, experiment_id);
  return read_rows<StoredThreshold>(*select);
}

void ThresholdTable::read_progress(std::int64_t experiment_id, AdaptiveProgress& progress) {
  auto select = db_.cached(
      "SELECT COALESCE(MAX(rounds), 0), COALESCE(SUM(status = 'converged'), 0), "
      "COALESCE(SUM(status = 'budget_spent'), 0) FROM thresholds WHERE experiment_id = ?");
  select->bind(1, experiment_id);
  if (select->step()) {
    progress.rounds = select->column_int64(0);
    progress.settled = select->column_int64(1);
    progress.budget_spent = select->column_int64(2);
  }
  while (select->step()) {
  }
}

}  // namespace bikeofc::storage::detail
