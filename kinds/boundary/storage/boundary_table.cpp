// The boundaries table (boundary_table.hpp).

#include "boundary/storage/boundary_table.hpp"

#include <string>

#include "record_columns.hpp"
#include "store_support.hpp"

namespace bikeofc::storage::detail {

void BoundaryTable::store(std::span<const StoredBoundary> rows) {
  static const std::string sql = "INSERT OR REPLACE INTO boundaries (" +
                                 column_list<StoredBoundary>() + ") VALUES (" +
                                 placeholders(core::field_count<StoredBoundary>) + ")";
  auto insert = db_.cached(sql);
  insert_rows(*insert, rows);
}

std::vector<StoredBoundary> BoundaryTable::read(std::int64_t experiment_id) {
  static const std::string sql = "SELECT " + column_list<StoredBoundary>() +
                                 " FROM boundaries WHERE experiment_id = ? ORDER BY grid_point";
  auto select = db_.cached(sql);
  select->bind(1, experiment_id);
  return read_rows<StoredBoundary>(*select);
}

void BoundaryTable::read_progress(std::int64_t experiment_id, AdaptiveProgress& progress) {
  auto select = db_.cached(
      "SELECT COALESCE(MAX(level), 0), COALESCE(SUM(status = 'done'), 0), 0 "
      "FROM boundaries WHERE experiment_id = ?");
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
