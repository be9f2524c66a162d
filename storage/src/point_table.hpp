#pragma once
// The points table (schemas/results.sql): an experiment's sweep points, one column per
// sweepable parameter of the registry (core/parameter_registry.hpp). Statements only:
// ResultStore holds the transactions.

#include <cstdint>
#include <optional>
#include <string>

#include "bikeofc/spec/experiment_spec.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

class PointTable {
 public:
  explicit PointTable(Connection& db);
  /// Stores one sweep point (its parameter columns by the registry's getters: a shorthand's
  /// is what the point has in common, NaN, so NULL, when nothing; a parameter of the other
  /// controller's law is NULL).
  void insert(std::int64_t experiment_id, const spec::SweepPoint& point);
  /// The experiment's highest point index; none without points.
  std::optional<std::int64_t> last_point(std::int64_t experiment_id);
  /// Deletes the experiment's points in [begin, end).
  void remove(std::int64_t experiment_id, std::int64_t begin, std::int64_t end);

 private:
  Connection& db_;
  std::string insert_sql_;
};

}  // namespace bikeofc::storage::detail
