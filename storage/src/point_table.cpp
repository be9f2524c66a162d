// The points table (point_table.hpp).

#include "point_table.hpp"

#include <cmath>

#include "bikeofc/core/parameter_registry.hpp"

namespace bikeofc::storage::detail {
namespace {

std::string points_insert_sql() {
  std::string columns = "experiment_id, point, values_json, model";
  std::string placeholders = "?, ?, ?, ?";
  for (const core::Parameter& parameter : core::parameters()) {
    if (!parameter.sweepable) continue;
    columns +=
        ", " + std::string(parameter.name);  // identifiers from the registry, never user text
    placeholders += ", ?";
  }
  return "INSERT INTO points (" + columns + ") VALUES (" + placeholders + ")";
}

}  // namespace

PointTable::PointTable(Connection& db) : db_(db), insert_sql_(points_insert_sql()) {}

void PointTable::insert(std::int64_t experiment_id, const spec::SweepPoint& point) {
  auto insert = db_.cached(insert_sql_);
  insert->bind(1, experiment_id);
  insert->bind(2, point.index);
  insert->bind(3, point.values.dump());
  insert->bind(4, std::string(core::to_string(point.point.model.kind)));
  int column = 5;
  for (const core::Parameter& parameter : core::parameters()) {
    if (!parameter.sweepable) continue;
    if (!parameter.applies_to(point.point)) {
      insert->bind_null(column++);
      continue;
    }
    if (!parameter.is_numeric()) {
      insert->bind(column++, std::string(parameter.get_choice(point.point)));
      continue;
    }
    const double value = parameter.get_number(point.point);
    if (std::isnan(value)) {
      insert->bind_null(column++);
    } else {
      insert->bind(column++, value);
    }
  }
  insert->step();
}

std::optional<std::int64_t> PointTable::last_point(std::int64_t experiment_id) {
  auto max_point = db_.cached("SELECT MAX(point) FROM points WHERE experiment_id = ?");
  max_point->bind(1, experiment_id);
  if (max_point->step() && !max_point->is_null(0)) return max_point->column_int64(0);
  return std::nullopt;
}

void PointTable::remove(std::int64_t experiment_id, std::int64_t begin, std::int64_t end) {
  auto remove =
      db_.cached("DELETE FROM points WHERE experiment_id = ? AND point >= ? AND point < ?");
  remove->bind(1, experiment_id);
  remove->bind(2, begin);
  remove->bind(3, end);
  remove->step();
}

}  // namespace bikeofc::storage::detail
