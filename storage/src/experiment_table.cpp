// The experiments table (experiment_table.hpp).

#include "experiment_table.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bikeofc/kinds/storage_kinds.hpp"
#include "failed_job_table.hpp"

namespace bikeofc::storage::detail {
namespace {

using nlohmann::json;

// The columns of read(). Files of older versions are read as they are (opened read-only, so
// not migrated): a version-3 file has no status_message, and before version 7 the counts
// were named for trials and a stability experiment had trials_per_point 1.
std::string experiment_columns(std::int64_t schema_version) {
  const bool results = schema_version >= 7;
  const std::string stored = failed_job_stored_sql("e.kind");
  return std::string(
             "SELECT e.id, e.name, e.status, e.spec_json, e.spec_hash, e.core_version, "
             "e.created_at, e.updated_at, ") +
         (results ? "e.results_total, e.results_done, " : "e.trials_total, e.trials_done, ") +
         // Failed results still missing, and those a resumed run stored since.
         "COALESCE((SELECT SUM(f.count - (" + stored +
         ")) FROM failed_jobs f WHERE f.experiment_id = e.id), 0), "
         "e.axes_json, " +
         (results ? "e.trials_per_point, "
                  : "CASE e.kind WHEN 'stability' THEN NULL ELSE e.trials_per_point END, ") +
         "e.seed, e.kind, " + (schema_version >= 4 ? "e.status_message" : "''") +
         ", COALESCE((SELECT SUM(" + stored +
         ") FROM failed_jobs f WHERE f.experiment_id = e.id), 0) FROM experiments e";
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
  auto insert = db_.cached(
      "INSERT INTO experiments (name, status, spec_json, spec_hash, core_version, axes_json, "
      "seed, trials_per_point, results_total, created_at, updated_at, kind) "
      "VALUES (?, 'accepting', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  insert->bind(1, experiment.name);
  insert->bind(2, experiment.document.dump());
  insert->bind(3, experiment.hash);
  insert->bind(4, core_version);
  insert->bind(5, json(experiment.axes).dump());
  insert->bind(6, static_cast<std::int64_t>(experiment.seed));
  if (auto trials = spec::trials_per_point(experiment.computation)) {
    insert->bind(7, *trials);
  } else {
    insert->bind_null(7);  // a stability experiment has no trials
  }
  insert->bind(8, experiment.results_total());
  insert->bind(9, now);
  insert->bind(10, now);
  insert->bind(11, std::string_view(spec::kind_name(experiment.computation)));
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

ExperimentRow ExperimentTable::read(StatementUse& row, bool with_progress) {
  ExperimentRow out;
  out.id = row->column_int64(0);
  out.name = row->column_text(1);
  out.status = experiment_status_from_string(row->column_text(2));
  out.spec_json = row->column_text(3);
  out.spec_hash = row->column_text(4);
  out.core_version = row->column_text(5);
  out.created_at = row->column_text(6);
  out.updated_at = row->column_text(7);
  out.results_total = row->column_int64(8);
  out.results_done = row->column_int64(9);
  out.results_failed = row->column_int64(10);
  out.axes = json::parse(row->column_text(11)).get<std::vector<std::string>>();
  const std::optional<std::int64_t> trials_per_point =
      row->is_null(12) ? std::nullopt : std::optional<std::int64_t>(row->column_int64(12));
  out.seed = static_cast<std::uint64_t>(row->column_int64(13));
  const std::string kind = row->column_text(14);
  auto computation = spec::computation_of_kind(kind, trials_per_point, out.spec_json);
  const auto& kinds = spec::kind_names();
  if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
    // A kind that a newer build added, widening the file's list (check_lists.hpp): refused.
    throw std::runtime_error("experiment " + std::to_string(out.id) + " has kind '" + kind +
                             "', which this build does not know (a newer bikeofc's: read it "
                             "with that one)");
  }
  if (!computation) {
    throw std::runtime_error("experiment " + std::to_string(out.id) + " has kind '" + kind +
                             "' and trials_per_point " +
                             (trials_per_point ? std::to_string(*trials_per_point) : "NULL") +
                             ", which the schema does not allow");
  }
  out.computation = *computation;
  out.status_message = row->column_text(15);
  out.results_retried = row->column_int64(16);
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
