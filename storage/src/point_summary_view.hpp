#pragma once
// The point_summary view (schemas/results.sql): each point's aggregates over its stored
// trials, computed by the view that users query too.

#include <cstdint>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

class PointSummaryView {
 public:
  PointSummaryView(Connection& db, std::int64_t schema_version)
      : db_(db), schema_version_(schema_version) {}
  /// ResultStore::point_summaries.
  std::vector<PointSummary> read(std::int64_t experiment_id);

 private:
  Connection& db_;
  std::int64_t schema_version_;
};

}  // namespace bikeofc::storage::detail
