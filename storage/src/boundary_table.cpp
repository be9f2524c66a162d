// The boundaries table (boundary_table.hpp).

#include "boundary_table.hpp"

#include <string>

#include "record_columns.hpp"
#include "store_support.hpp"

namespace bikeofc::storage::detail {

void BoundaryTable::store(std::span<const StoredBoundary> rows) {
  static const std::string sql = "INSERT OR REPLACE INTO boundaries (" +
                                 column_list<StoredBoundary>() + ") VALUES (" +
                                 placeholders(core::field_count<StoredBoundary>) + ")";
  auto insert = db_.cached(sql);
  for (const StoredBoundary& row : rows) {
    insert->reset();
    int index = 1;
    bind_fields(*insert, index, row);
    insert->step();
  }
}

std::vector<StoredBoundary> BoundaryTable::read(std::int64_t experiment_id) {
  static const std::string sql = "SELECT " + column_list<StoredBoundary>() +
                                 " FROM boundaries WHERE experiment_id = ? ORDER BY grid_point";
  std::vector<StoredBoundary> rows;
  auto select = db_.cached(sql);
  select->bind(1, experiment_id);
  while (select->step()) {
    StoredBoundary row;
    int column = 0;
    read_fields(*select, column, row);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace bikeofc::storage::detail
