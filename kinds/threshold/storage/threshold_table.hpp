#pragma once
// The thresholds table (schemas/results.sql, version 9): one row per threshold of a
// "kind": "threshold" experiment, StoredThreshold's field list (below): the INSERT's and the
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
struct RecordFields<storage::StoredThreshold> {
  using Record = storage::StoredThreshold;
  static constexpr std::tuple fields{
      RecordField{"experiment_id", &Record::experiment_id, "", "its experiment"},
      RecordField{"grid_point", &Record::grid_point, "", "the point of the axes but the stimulus"},
      RecordField{"edge", &Record::edge, "", "'single', 'lower' or 'upper'"},
      RecordField{"values_json", &Record::values, "", "the grid point's values by axis name"},
      RecordField{"status", &Record::status, "", "'running', 'converged' or 'budget_spent'"},
      RecordField{"estimate", &Record::estimate, "stimulus", "the posterior median"},
      RecordField{"interval_low", &Record::interval_low, "stimulus", "credible interval, low end"},
      RecordField{"interval_high", &Record::interval_high, "stimulus", "and its high end"},
      RecordField{"credibility", &Record::credibility, "", "the interval's credibility"},
      RecordField{"trials", &Record::trials, "", "trials run for it"},
      RecordField{"skids", &Record::skids, "", "of which skidded"},
      RecordField{"rounds", &Record::rounds, "", "rounds planned"},
      RecordField{"curve_threshold", &Record::curve_threshold, "stimulus", "the fitted curve's"},
      RecordField{"curve_slope", &Record::curve_slope, "per range", "the fitted curve's slope"},
      RecordField{"curve_lapse", &Record::curve_lapse, "", "the fitted curve's lapse rate"},
  };
};
static_assert(field_count<storage::StoredThreshold> == member_count<storage::StoredThreshold>(),
              "every member of StoredThreshold is listed");
}  // namespace bikeofc::core

namespace bikeofc::storage::detail {

/// The schema version that added the thresholds table (and the kind).
inline constexpr std::int64_t kThresholdsSchemaVersion = 9;

class ThresholdTable {
 public:
  explicit ThresholdTable(Connection& db) : db_(db) {}
  /// Writes the rows, each replacing the row of its experiment, grid point and edge.
  void store(std::span<const StoredThreshold> rows);
  /// The experiment's rows by grid point then edge (lower before upper).
  std::vector<StoredThreshold> read(std::int64_t experiment_id);
  /// The experiment's progress from its rows: rounds (the most of one threshold), settled
  /// (converged) and budget_spent; left as they are when it has none.
  void read_progress(std::int64_t experiment_id, AdaptiveProgress& progress);

 private:
  Connection& db_;
};

}  // namespace bikeofc::storage::detail
