// The trial_rows table (trial_row_table.hpp).

#include "trials/storage/trial_row_table.hpp"

#include <algorithm>
#include <map>
#include <string>

#include "experiment_point_filter.hpp"
#include "record_columns.hpp"
#include "result_provenance.hpp"
#include "result_row_inserts.hpp"
#include "store_support.hpp"
#include "trials/storage/known_trial_points.hpp"

namespace bikeofc::storage::detail {
namespace {

constexpr std::size_t kTrialColumns =
    4 + core::field_count<core::TrialResult> + kTrialProvenanceColumnCount;

// The TrialResult columns as a file of `schema_version` has them: an older file read as it
// is (read-only) has no balance_metric, which reads as NULL (absent).
std::string stored_trial_columns(std::int64_t schema_version) {
  std::string names = column_names<core::TrialResult>();
  if (schema_version < kBalanceMetricSchemaVersion) {
    const std::string column = ", balance_metric";
    names.replace(names.find(column), column.size(), ", NULL");
  }
  return names;
}

std::string trial_insert_sql(std::size_t rows) {
  return multi_row_insert("INSERT INTO trial_rows (experiment_id, point, trial, seed" +
                              column_names<core::TrialResult>() + kTrialProvenanceColumns + ")",
                          kTrialColumns, rows,
                          " ON CONFLICT (experiment_id, point, trial) DO NOTHING");
}

const InsertSql& trial_inserts() {
  static std::map<std::size_t, InsertSql> made;
  return inserts(made, trial_insert_sql);
}

}  // namespace

std::string TrialRowTable::failed_job_stored_sql() {
  return "(SELECT COUNT(*) FROM trials t WHERE t.experiment_id = f.experiment_id AND t.point = "
         "f.point AND t.trial >= f.first_trial AND t.trial < f.first_trial + f.count)";
}

std::string TrialRowTable::table() const {
  // Before version 13 the trials table itself, of a file read as it is.
  return schema_version_ >= kTrialRowsSchemaVersion ? "trial_rows" : "trials";
}

std::int64_t TrialRowTable::insert(std::span<const StoredTrial> trials) {
  const auto name_trial = [](const StoredTrial& trial) {
    return "trial (experiment " + std::to_string(trial.experiment_id) + ", point " +
           std::to_string(trial.point) + ", trial " + std::to_string(trial.trial) + ")";
  };
  // Rows are bound inside the batch's transaction: so is the check of their points.
  KnownTrialPoints points(db_);
  return insert_results(
      db_, trials, trial_inserts(), std::to_string(trials.size()) + " trials",
      [&](Statement& insert, int& index, const StoredTrial& trial) {
        points.require(trial, name_trial);
        insert.bind(index++, trial.experiment_id);
        insert.bind(index++, trial.point);
        insert.bind(index++, trial.trial);
        // Two's complement, read back exactly.
        insert.bind(index++, static_cast<std::int64_t>(trial.seed));
        bind_fields(insert, index, trial.result);
      },
      [](Connection& db, const ProvenanceColumns& columns) {
        return TrialProvenanceIds(db, columns.now);
      },
      name_trial);
}

std::vector<StoredTrial> TrialRowTable::read(std::int64_t experiment_id,
                                             std::optional<std::int64_t> point) {
  std::vector<StoredTrial> rows;
  const std::string sql = "SELECT experiment_id, point, trial, seed" +
                          stored_trial_columns(schema_version_) +
                          ", worker, run_seconds, core_version, build_flags FROM trials WHERE " +
                          std::string(kExperimentPointFilter) + " ORDER BY point, trial";
  auto select = db_.cached(sql);
  bind_experiment_point(*select, experiment_id, point);
  while (select->step()) {
    StoredTrial t;
    t.experiment_id = select->column_int64(0);
    t.point = select->column_int64(1);
    t.trial = select->column_int64(2);
    t.seed = static_cast<std::uint64_t>(select->column_int64(3));
    int column = 4;
    read_fields(*select, column, t.result);
    t.worker = select->column_text(column++);
    t.run_seconds = select->column_double(column++);
    t.core_version = select->column_text(column++);
    t.build_flags = select->column_text(column++);
    rows.push_back(std::move(t));
  }
  return rows;
}

std::vector<std::pair<std::int64_t, std::int64_t>> TrialRowTable::keys(std::int64_t experiment_id,
                                                                       std::int64_t point_begin,
                                                                       std::int64_t point_end) {
  std::vector<std::pair<std::int64_t, std::int64_t>> keys;
  auto select = db_.cached("SELECT point, trial FROM " + table() +
                           " WHERE experiment_id = ? AND point >= ? AND point < ? ORDER BY point, "
                           "trial");
  select->bind(1, experiment_id);
  select->bind(2, point_begin);
  select->bind(3, point_end);
  while (select->step()) keys.emplace_back(select->column_int64(0), select->column_int64(1));
  return keys;
}

std::vector<TrialOutcomeKey> TrialRowTable::outcomes(std::int64_t experiment_id) {
  std::vector<TrialOutcomeKey> outcomes;
  auto select = db_.cached("SELECT point, trial, skid FROM " + table() +
                           " WHERE experiment_id = ? ORDER BY point, trial");
  select->bind(1, experiment_id);
  while (select->step()) {
    outcomes.push_back(
        {select->column_int64(0), select->column_int64(1), select->column_int64(2) != 0});
  }
  return outcomes;
}

std::vector<TrialOutcomeKey> TrialRowTable::outcomes_after(std::int64_t experiment_id,
                                                           std::int64_t* after) {
  std::vector<TrialOutcomeKey> outcomes;
  // "+experiment_id" keeps SQLite off the primary key's index: the rowid range is the
  // trials stored since, of every experiment, fewer than this experiment's all.
  auto select = db_.cached("SELECT rowid, point, trial, skid FROM " + table() +
                           " WHERE rowid > ? AND +experiment_id = ?");
  select->bind(1, *after);
  select->bind(2, experiment_id);
  while (select->step()) {
    *after = std::max(*after, select->column_int64(0));
    outcomes.push_back(
        {select->column_int64(1), select->column_int64(2), select->column_int64(3) != 0});
  }
  std::sort(outcomes.begin(), outcomes.end(), [](const auto& a, const auto& b) {
    return std::make_pair(a.point, a.trial) < std::make_pair(b.point, b.trial);
  });
  return outcomes;
}

}  // namespace bikeofc::storage::detail
