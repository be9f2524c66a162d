#pragma once
// The thresholds table (schemas/results.sql, version 9): one row per threshold of a
// "kind": "threshold" experiment, StoredThreshold's field list (below): the INSERT's and the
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
struct RecordFields<storage::StoredThreshold> {
  using Record = storage::StoredThreshold;
  static constexpr std::tuple fields{
      BIKEOFC_RECORD_FIELD(
          experiment_id, "experiment_id", "",
          "its experiment") BIKEOFC_RECORD_FIELD(grid_point, "grid_point", "",
                                                 "the point of the axes but the stimulus")
          BIKEOFC_RECORD_FIELD(edge, "edge", "", "'single', 'lower' or 'upper'")
              BIKEOFC_RECORD_FIELD(values, "values_json", "",
                                   "the grid point's values by axis name")
                  BIKEOFC_RECORD_FIELD(status, "status", "",
                                       "'running', 'converged' or 'budget_spent'")
                      BIKEOFC_RECORD_FIELD(
                          estimate, "estimate", "stimulus",
                          "the posterior median") BIKEOFC_RECORD_FIELD(interval_low, "interval_low",
                                                                       "stimulus",
                                                                       "credible interval, low end")
                          BIKEOFC_RECORD_FIELD(
                              interval_high, "interval_high", "stimulus",
                              "and its high end") BIKEOFC_RECORD_FIELD(credibility, "credibility",
                                                                       "",
                                                                       "the interval's credibility")
                              BIKEOFC_RECORD_FIELD(trials, "trials", "", "trials run for it")
                                  BIKEOFC_RECORD_FIELD(skids, "skids", "", "of which skidded")
                                      BIKEOFC_RECORD_FIELD(rounds, "rounds", "", "rounds planned")
                                          BIKEOFC_RECORD_FIELD(curve_threshold, "curve_threshold",
                                                               "stimulus", "the fitted curve's")
                                              BIKEOFC_RECORD_FIELD(curve_slope, "curve_slope",
                                                                   "per range",
                                                                   "the fitted curve's slope")
                                                  BIKEOFC_RECORD_FIELD(
                                                      curve_lapse, "curve_lapse", "",
                                                      "the fitted curve's lapse rate")};
};
static_assert(field_count<storage::StoredThreshold> == member_count<storage::StoredThreshold>(),
              "every member of StoredThreshold is listed");
}  // namespace bikeofc::core

namespace bikeofc::storage::detail {

class ThresholdTable {
 public:
  explicit ThresholdTable(Connection& db) : db_(db) {}
  /// Writes the rows, each replacing the row of its experiment, grid point and edge.
  void store(std::span<const StoredThreshold> rows);
  /// The experiment's rows by grid point then edge (lower before upper).
  std::vector<StoredThreshold> read(std::int64_t experiment_id);

 private:
  Connection& db_;
};

}  // namespace bikeofc::storage::detail
