#pragma once
// The boundaries table (schemas/results.sql, version 10): one row per traced boundary of a
// "kind": "boundary" experiment, StoredBoundary's field list (below): the INSERT's and the
// SELECT's columns and binds come from it, so that a column is named once here and once in the
// schema. Statements only: ResultStore holds the transactions.

#include <cstdint>
#include <span>
#include <tuple>
#include <vector>

#include "bikeofc/core/record_fields.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::core {
template <>
struct RecordFields<storage::StoredBoundary> {
  using Record = storage::StoredBoundary;
  static constexpr std::tuple fields{
      BIKEOFC_RECORD_FIELD(experiment_id, "experiment_id", "", "its experiment")
          BIKEOFC_RECORD_FIELD(grid_point, "grid_point", "",
                               "the point of the axes but the plane's")
              BIKEOFC_RECORD_FIELD(values, "values_json", "",
                                   "the grid point's values by axis name")
                  BIKEOFC_RECORD_FIELD(status, "status", "", "'tracing' or 'done'")
                      BIKEOFC_RECORD_FIELD(level, "level", "",
                                           "the level being analysed (0: the coarse grid)")
                          BIKEOFC_RECORD_FIELD(evaluations, "evaluations", "", "points analysed")
                              BIKEOFC_RECORD_FIELD(lattice_points, "lattice_points", "",
                                                   "the finest lattice's side")
                                  BIKEOFC_RECORD_FIELD(stable_fraction, "stable_fraction", "",
                                                       "share classified stable")
      // Dumped with 17 significant digits, so that the polylines read back bit for bit.
      BIKEOFC_RECORD_FIELD(polylines, "polylines_json", "plane units", "[[[x, y], ...], ...]")};
};
static_assert(field_count<storage::StoredBoundary> == member_count<storage::StoredBoundary>(),
              "every member of StoredBoundary is listed");
}  // namespace bikeofc::core

namespace bikeofc::storage::detail {

class BoundaryTable {
 public:
  explicit BoundaryTable(Connection& db) : db_(db) {}
  /// Writes the rows, each replacing the row of its experiment and grid point.
  void store(std::span<const StoredBoundary> rows);
  /// The experiment's rows by grid point.
  std::vector<StoredBoundary> read(std::int64_t experiment_id);

 private:
  Connection& db_;
};

}  // namespace bikeofc::storage::detail
