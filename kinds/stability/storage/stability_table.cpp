// The stability table (stability_table.hpp).

#include "stability/storage/stability_table.hpp"

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "record_columns.hpp"
#include "result_provenance.hpp"
#include "result_row_inserts.hpp"
#include "store_support.hpp"

namespace bikeofc::storage::detail {
namespace {

constexpr std::size_t kStabilityColumns = 2 + core::field_count<core::DiscreteStability> +
                                          core::field_count<core::ContinuousStability> +
                                          kProvenanceColumnCount;

std::string stability_insert_sql(std::size_t rows) {
  return multi_row_insert(
      "INSERT INTO stability (experiment_id, point" + column_names<core::DiscreteStability>() +
          column_names<core::ContinuousStability>() + kProvenanceColumns + ")",
      kStabilityColumns, rows, " ON CONFLICT (experiment_id, point) DO NOTHING");
}

const InsertSql& stability_inserts() {
  static std::map<std::size_t, InsertSql> made;
  return inserts(made, stability_insert_sql);
}

}  // namespace

std::string StabilityTable::failed_job_stored_sql() {
  return "(SELECT COUNT(*) FROM stability s WHERE s.experiment_id = f.experiment_id AND s.point "
         "= f.point)";
}

std::int64_t StabilityTable::insert(std::span<const StoredStability> rows) {
  return insert_results(
      db_, rows, stability_inserts(), std::to_string(rows.size()) + " stability analyses",
      [](Statement& insert, int& index, const StoredStability& row) {
        insert.bind(index++, row.experiment_id);
        insert.bind(index++, row.point);
        bind_fields(insert, index, row.stability.sampled);
        if (row.stability.continuous) {
          bind_fields(insert, index, *row.stability.continuous);
        } else {
          bind_absent_fields<core::ContinuousStability>(insert, index);  // an OFC point
        }
      },
      [](Connection&, const ProvenanceColumns& columns) { return columns; },
      [](const StoredStability& row) {
        return "the stability of experiment " + std::to_string(row.experiment_id) + " point " +
               std::to_string(row.point);
      });
}

std::vector<PointStabilityRow> StabilityTable::points(std::int64_t experiment_id) {
  std::vector<PointStabilityRow> out;
  static const std::string sql = "SELECT p.point, p.values_json, s.point IS NOT NULL" +
                                 column_names<core::DiscreteStability>("s.") +
                                 column_names<core::ContinuousStability>("s.") +
                                 " FROM points p LEFT JOIN stability s ON s.experiment_id = "
                                 "p.experiment_id AND s.point = p.point "
                                 "WHERE p.experiment_id = ? ORDER BY p.point";
  auto select = db_.cached(sql);
  select->bind(1, experiment_id);
  while (select->step()) {
    PointStabilityRow row;
    row.point = select->column_int64(0);
    row.values = nlohmann::json::parse(select->column_text(1));
    if (select->column_int64(2) != 0) {
      core::PointStability a;
      int column = 3;
      read_fields(*select, column, a.sampled);
      a.continuous = read_optional_fields<core::ContinuousStability>(*select, column);
      row.stability = a;
    }
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<std::pair<std::int64_t, core::PointStability>> StabilityTable::analyses(
    std::int64_t experiment_id) {
  std::vector<std::pair<std::int64_t, core::PointStability>> out;
  static const std::string sql = "SELECT s.point" + column_names<core::DiscreteStability>("s.") +
                                 column_names<core::ContinuousStability>("s.") +
                                 " FROM stability s WHERE s.experiment_id = ? ORDER BY s.point";
  auto select = db_.cached(sql);
  select->bind(1, experiment_id);
  while (select->step()) {
    core::PointStability a;
    int column = 1;
    read_fields(*select, column, a.sampled);
    a.continuous = read_optional_fields<core::ContinuousStability>(*select, column);
    out.emplace_back(select->column_int64(0), a);
  }
  return out;
}

std::vector<std::int64_t> StabilityTable::analysed_points(std::int64_t experiment_id,
                                                          std::int64_t point_begin,
                                                          std::int64_t point_end) {
  std::vector<std::int64_t> points;
  auto select = db_.cached(
      "SELECT point FROM stability WHERE experiment_id = ? AND point >= ? AND point < ? "
      "ORDER BY point");
  select->bind(1, experiment_id);
  select->bind(2, point_begin);
  select->bind(3, point_end);
  while (select->step()) points.push_back(select->column_int64(0));
  return points;
}

}  // namespace bikeofc::storage::detail
