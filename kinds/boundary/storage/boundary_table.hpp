#pragma once
// The boundaries table (schemas/results.sql, version 10): one row per traced boundary of a
// "kind": "boundary" experiment, StoredBoundary's field list (below): the INSERT's and the
// SELECT's columns and binds come from it, so that a column is named once here and once in the
// schema. Statements only: ResultStore holds the transactions.

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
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
      RecordField{"experiment_id", &Record::experiment_id, "", "its experiment"},
      RecordField{"grid_point", &Record::grid_point, "", "the point of the axes but the plane's"},
      RecordField{"values_json", &Record::values, "", "the grid point's values by axis name"},
      RecordField{"status", &Record::status, "", "'tracing' or 'done'"},
      RecordField{"level", &Record::level, "", "the level being analysed (0: the coarse grid)"},
      RecordField{"evaluations", &Record::evaluations, "", "points analysed"},
      RecordField{"lattice_points", &Record::lattice_points, "", "the finest lattice's side"},
      RecordField{"stable_fraction", &Record::stable_fraction, "", "share classified stable"},
      // Dumped with 17 significant digits, so that the polylines read back bit for bit.
      RecordField{"polylines_json", &Record::polylines, "plane units", "[[[x, y], ...], ...]"},
  };
};
static_assert(field_count<storage::StoredBoundary> == member_count<storage::StoredBoundary>(),
              "every member of StoredBoundary is listed");
}  // namespace bikeofc::core

namespace bikeofc::storage::detail {

/// The schema version that added the boundaries table (and the kind).
inline constexpr std::int64_t kBoundariesSchemaVersion = 10;

class BoundaryTable {
 public:
  explicit BoundaryTable(Connection& db) : db_(db) {}
  /// Writes the rows, each replacing the row of its experiment and grid point.
  void store(std::span<const StoredBoundary> rows);
  /// The experiment's rows by grid point.
  std::vector<StoredBoundary> read(std::int64_t experiment_id);
  /// The experiment's progress from its rows: rounds (the most levels done of one boundary)
  /// and settled (done); left as they are when it has none.
  void read_progress(std::int64_t experiment_id, AdaptiveProgress& progress);

 private:
  Connection& db_;
};

}  // namespace bikeofc::storage::detail
