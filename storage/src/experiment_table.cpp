// The experiments table (experiment_table.hpp).

#include "experiment_table.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bikeofc/kinds/storage_kinds.hpp"
#include "failed_job_table.hpp"
#include "record_columns.hpp"
#include "store_support.hpp"

namespace bikeofc::storage::detail {
namespace {

// A field of read() as a file of `schema_version` has it: its column, or what an older file
// (read as it is: opened read-only, so not migrated) has instead (a version-3 file has no
// status_message; before version 7 the counts were named for trials), or a count of the
// experiment's failed results.
std::string field_sql(std::string_view field, std::int64_t schema_version) {
  if (field == "results_failed") {  // still missing
    return "COALESCE((SELECT SUM(f.count - (" + failed_job_stored_sql("e.kind") +
           ")) FROM failed_jobs f WHERE f.experiment_id = e.id), 0)";
  }
  if (field == "results_retried") {  // stored since by a resumed run
    return "COALESCE((SELECT SUM(" + failed_job_stored_sql("e.kind") +
           ") FROM failed_jobs f WHERE f.experiment_id = e.id), 0)";
  }
  if (schema_version < 7 && field == "results_total") return "e.trials_total";
  if (schema_version < 7 && field == "results_done") return "e.trials_done";
  if (schema_version < 4 && field == "status_message") return "''";
  return "e." + std::string(field);  // identifiers of the fixed field lists, never user text
}

template <class Record>
std::string field_list_sql(std::int64_t schema_version) {
  std::string sql;
  core::for_each_field<Record>([&](const auto& field) {
    if (!sql.empty()) sql += ", ";
    sql += field_sql(field.name, schema_version);
  });
  return sql;
}

// The statement of read(): ExperimentState's fields, then ExperimentColumns'.
std::string experiment_columns(std::int64_t schema_version) {
  return "SELECT " + field_list_sql<ExperimentState>(schema_version) + ", " +
         field_list_sql<ExperimentColumns>(schema_version) + " FROM experiments e";
}

// The experiment's computation from its stored kind, trials per point and spec. Before
// version 7 every kind stored a trials_per_point (a stability experiment's was 1): a kind that
// takes none is read without it.
std::optional<spec::Computation> stored_computation(const ExperimentColumns& columns,
                                                    std::int64_t schema_version) {
  auto computation =
      spec::computation_of_kind(columns.kind, columns.trials_per_point, columns.spec_json);
  if (!computation && schema_version < 7 && columns.trials_per_point)
    computation = spec::computation_of_kind(columns.kind, std::nullopt, columns.spec_json);
  return computation;
}

}  // namespace

void add_results_done(
    Connection& db, const std::vector<std::pair<std::int64_t, std::int64_t>>& added_by_experiment) {
  for (const auto& [experiment_id, added] : added_by_experiment) {
    if (added == 0) continue;
    auto count = db.cached("UPDATE experiments SET results_done = results_done + ? WHERE id = ?");
    count->bind(1, added);
    count->bind(2, experiment_id);
    count->step();
  }
}

std::int64_t ExperimentTable::insert_accepting(const spec::ExperimentSpec& experiment,
                                               std::string_view core_version,
                                               const std::string& now) {
  static const std::string sql = "INSERT INTO experiments (status" +
                                 column_names<ExperimentColumns>() + ") VALUES ('accepting', " +
                                 placeholders(core::field_count<ExperimentColumns>) + ")";
  const ExperimentColumns columns{experiment.name,
                                  experiment.document.dump(),
                                  experiment.hash,
                                  std::string(core_version),
                                  experiment.axes,
                                  experiment.seed,
                                  spec::trials_per_point(experiment.computation),
                                  experiment.results_total(),
                                  now,
                                  now,
                                  spec::kind_name(experiment.computation)};
  auto insert = db_.cached(sql);
  int index = 1;
  bind_fields(*insert, index, columns);
  insert->step();
  return db_.last_insert_id();
}

void ExperimentTable::mark_queued(std::int64_t id) {
  auto queue = db_.cached("UPDATE experiments SET status = 'queued' WHERE id = ?");
  queue->bind(1, id);
  queue->step();
}

std::vector<std::int64_t> ExperimentTable::accepting_ids() {
  std::vector<std::int64_t> ids;
  auto select = db_.cached("SELECT id FROM experiments WHERE status = 'accepting' ORDER BY id");
  while (select->step()) ids.push_back(select->column_int64(0));
  return ids;
}

void ExperimentTable::delete_accepting(std::int64_t id) {
  auto remove = db_.cached("DELETE FROM experiments WHERE id = ? AND status = 'accepting'");
  remove->bind(1, id);
  remove->step();
}

bool ExperimentTable::update_status(std::int64_t id, ExperimentStatus status,
                                    std::string_view message, const std::string& now) {
  auto update = db_.cached(
      "UPDATE experiments SET status = ?, status_message = ?, updated_at = ? WHERE id = ?");
  update->bind(1, to_string(status));
  update->bind(2, message);
  update->bind(3, now);
  update->bind(4, id);
  update->step();
  return db_.changes() != 0;
}

void ExperimentTable::touch(std::int64_t id, const std::string& now) {
  auto touch = db_.cached("UPDATE experiments SET updated_at = ? WHERE id = ?");
  touch->bind(1, now);
  touch->bind(2, id);
  touch->step();
}

void bind_value(Statement& statement, int index, ExperimentStatus status) {
  statement.bind(index, to_string(status));
}

void read_value(const Statement& statement, int column, ExperimentStatus& status) {
  status = experiment_status_from_string(statement.column_text(column));
}

ExperimentRow ExperimentTable::read(StatementUse& row, bool with_progress) {
  ExperimentState state;
  ExperimentColumns columns;
  int column = 0;
  read_fields(*row, column, state);
  read_fields(*row, column, columns);
  auto computation = stored_computation(columns, schema_version_);  // before the moves below
  ExperimentRow out;
  out.id = state.id;
  out.name = std::move(columns.name);
  out.status = state.status;
  out.status_message = std::move(state.status_message);
  out.spec_json = std::move(columns.spec_json);
  out.spec_hash = std::move(columns.spec_hash);
  out.core_version = std::move(columns.core_version);
  out.created_at = std::move(columns.created_at);
  out.updated_at = std::move(columns.updated_at);
  out.results_total = columns.results_total;
  out.results_done = state.results_done;
  out.results_failed = state.results_failed;
  out.results_retried = state.results_retried;
  out.axes = std::move(columns.axes);
  out.seed = columns.seed;
  const auto& kinds = spec::kind_names();
  if (std::find(kinds.begin(), kinds.end(), columns.kind) == kinds.end()) {
    // A kind that a newer build added, widening the file's list (check_lists.hpp): refused.
    throw std::runtime_error("experiment " + std::to_string(out.id) + " has kind '" + columns.kind +
                             "', which this build does not know (a newer bikeofc's: read it "
                             "with that one)");
  }
  if (!computation) {
    throw std::runtime_error(
        "experiment " + std::to_string(out.id) + " has kind '" + columns.kind +
        "' and trials_per_point " +
        (columns.trials_per_point ? std::to_string(*columns.trials_per_point) : "NULL") +
        ", which the schema does not allow");
  }
  out.computation = *computation;
  if (with_progress) read_adaptive_progress(out);
  return out;
}

// The experiment's progress in its kind's own terms (a threshold's or boundary's), if any.
void ExperimentTable::read_adaptive_progress(ExperimentRow& row) {
  row.adaptive = std::visit(
      [&]<class Kind>(const Kind& computation) {
        return StorageKind<Kind>::progress(db_, schema_version_, computation, row);
      },
      row.computation);
}

std::vector<ExperimentRow> ExperimentTable::all() {
  std::vector<ExperimentRow> rows;
  auto select = db_.cached(experiment_columns(schema_version_) + " ORDER BY e.id");
  while (select->step()) rows.push_back(read(select));
  return rows;
}

std::optional<ExperimentRow> ExperimentTable::find(std::int64_t id) {
  auto select = db_.cached(experiment_columns(schema_version_) + " WHERE e.id = ?");
  select->bind(1, id);
  if (!select->step()) return std::nullopt;
  return read(select);
}

std::optional<ExperimentRow> ExperimentTable::latest_with_hash(std::string_view spec_hash,
                                                               std::string_view core_version) {
  auto select = db_.cached(experiment_columns(schema_version_) +
                           " WHERE e.spec_hash = ? AND e.core_version = ? AND e.status != "
                           "'accepting' ORDER BY e.id DESC LIMIT 1");
  select->bind(1, spec_hash);
  select->bind(2, core_version);
  if (!select->step()) return std::nullopt;
  ExperimentRow row = read(select, false);
  while (select->step()) {
  }
  read_adaptive_progress(row);
  return row;
}

std::optional<ExperimentRow> ExperimentTable::unfinished_with_hash(std::string_view spec_hash,
                                                                   std::string_view core_version) {
  // Newest first; the statuses are checked here, with is_resumable, so that they are listed once.
  auto select = db_.cached(experiment_columns(schema_version_) +
                           " WHERE e.spec_hash = ? AND e.core_version = ? ORDER BY e.id DESC");
  select->bind(1, spec_hash);
  select->bind(2, core_version);
  while (select->step()) {
    ExperimentRow row = read(select, false);
    if (!is_resumable(row.status)) continue;
    read_adaptive_progress(row);
    return row;
  }
  return std::nullopt;
}

}  // namespace bikeofc::storage::detail
