// The SQLite result database (result_store.hpp, schemas/results.sql).

#include "bikeofc/storage/result_store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "bikeofc/analysis/distributions.hpp"
#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/storage/database_lock.hpp"
#include "known_trial_points.hpp"
#include "record_columns.hpp"
#include "result_provenance.hpp"
#include "results_schema.hpp"
#include "schema_migration.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage {
namespace {

using detail::Connection;
using detail::ProvenanceColumns;
using detail::Transaction;
using detail::TrialProvenanceIds;
using nlohmann::json;

/// ISO 8601 UTC with milliseconds, e.g. 2026-01-31T12:00:00.123Z.
std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                static_cast<int>(millis));
  return text;
}

// The math functions the views use (sqrt, ln, exp, power), for an SQLite built without its
// own (SQLITE_ENABLE_MATH_FUNCTIONS, 3.35+). As SQLite's: NULL in, or outside the domain,
// gives NULL.
template <double (*function)(double), bool (*in_domain)(double)>
void unary_math_function(sqlite3_context* context, int, sqlite3_value** arguments) {
  if (sqlite3_value_type(arguments[0]) == SQLITE_NULL) {
    sqlite3_result_null(context);
    return;
  }
  const double x = sqlite3_value_double(arguments[0]);
  if (!in_domain(x)) {
    sqlite3_result_null(context);
  } else {
    sqlite3_result_double(context, function(x));
  }
}

void power_function(sqlite3_context* context, int, sqlite3_value** arguments) {
  if (sqlite3_value_type(arguments[0]) == SQLITE_NULL ||
      sqlite3_value_type(arguments[1]) == SQLITE_NULL) {
    sqlite3_result_null(context);
    return;
  }
  sqlite3_result_double(
      context, std::pow(sqlite3_value_double(arguments[0]), sqlite3_value_double(arguments[1])));
}

double square_root(double x) { return std::sqrt(x); }
double natural_log(double x) { return std::log(x); }
double exponential(double x) { return std::exp(x); }
bool non_negative(double x) { return x >= 0; }
bool positive(double x) { return x > 0; }
bool any_number(double) { return true; }

void ensure_math_functions(Connection& connection) {
  struct Function {
    const char* name;
    int arguments;
    void (*implementation)(sqlite3_context*, int, sqlite3_value**);
  };
  const Function functions[] = {{"sqrt", 1, unary_math_function<square_root, non_negative>},
                                {"ln", 1, unary_math_function<natural_log, positive>},
                                {"exp", 1, unary_math_function<exponential, any_number>},
                                {"power", 2, power_function}};
  for (const Function& f : functions) {
    const std::string probe_sql =
        std::string("SELECT ") + f.name + (f.arguments == 1 ? "(4.0)" : "(4.0, 0.5)");
    sqlite3_stmt* probe = nullptr;
    const bool available = sqlite3_prepare_v2(connection.handle(), probe_sql.c_str(), -1, &probe,
                                              nullptr) == SQLITE_OK;
    sqlite3_finalize(probe);
    if (!available) {
      sqlite3_create_function_v2(connection.handle(), f.name, f.arguments,
                                 SQLITE_UTF8 | SQLITE_DETERMINISTIC, nullptr, f.implementation,
                                 nullptr, nullptr, nullptr);
    }
  }
}

// The columns of read_experiment. Files of older versions are read as they are (opened
// read-only, so not migrated): a version-3 file has no status_message, and before version 7
// the counts were named for trials and a stability experiment had trials_per_point 1.
// A failed job's results stored since (a resumed run computed them): its trials in the job's
// range, or its point's analysis (a failed analysis is first_trial 0, count 1). Of failed_jobs
// f, whose experiment's kind is `kind`.
std::string failed_job_stored_sql(const std::string& kind) {
  return "CASE WHEN " + kind +
         " IN ('stability', 'boundary') THEN (SELECT COUNT(*) FROM stability s WHERE "
         "s.experiment_id = f.experiment_id AND s.point = f.point) ELSE (SELECT COUNT(*) FROM "
         "trials t WHERE t.experiment_id = f.experiment_id AND t.point = f.point AND t.trial >= "
         "f.first_trial AND t.trial < f.first_trial + f.count) END";
}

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

ExperimentRow read_experiment(detail::StatementUse& row) {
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
  if (!computation) {
    throw std::runtime_error("experiment " + std::to_string(out.id) + " has kind '" + kind +
                             "' and trials_per_point " +
                             (trials_per_point ? std::to_string(*trials_per_point) : "NULL") +
                             ", which the schema does not allow");
  }
  out.computation = *computation;
  out.status_message = row->column_text(15);
  out.results_retried = row->column_int64(16);
  return out;
}

// A threshold or boundary experiment's progress from its thresholds or boundaries rows (none
// before its first round is planned; the tables came with schema versions 9 and 10).
void read_adaptive_progress(Connection& connection, std::int64_t schema_version,
                            ExperimentRow& row) {
  const auto* threshold = std::get_if<spec::ThresholdComputation>(&row.computation);
  const auto* boundary = std::get_if<spec::BoundaryComputation>(&row.computation);
  if (!threshold && !boundary) return;
  AdaptiveProgress progress;
  if (threshold) {
    progress.rounds_limit =
        (threshold->trial_budget + threshold->round_size - 1) / threshold->round_size;
    progress.targets = row.results_total / std::max<std::int64_t>(threshold->trial_budget, 1);
  } else {
    progress.rounds_limit = boundary->settings.levels + 1;
    progress.targets = row.results_total / std::max<std::int64_t>(boundary->plane_points(), 1);
  }
  if (schema_version >= (threshold ? 9 : 10)) {
    auto select = connection.cached(
        threshold ? "SELECT COALESCE(MAX(rounds), 0), COALESCE(SUM(status = 'converged'), 0), "
                    "COALESCE(SUM(status = 'budget_spent'), 0) FROM thresholds "
                    "WHERE experiment_id = ?"
                  : "SELECT COALESCE(MAX(level), 0), COALESCE(SUM(status = 'done'), 0), 0 "
                    "FROM boundaries WHERE experiment_id = ?");
    select->bind(1, row.id);
    if (select->step()) {
      progress.rounds = select->column_int64(0);
      progress.settled = select->column_int64(1);
      progress.budget_spent = select->column_int64(2);
    }
    while (select->step()) {
    }
  }
  row.adaptive = progress;
}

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

// The columns beside a result record's: who computed it, and when it was stored (a trial
// row has its run_seconds and a provenance_id instead: kTrialProvenanceColumns).
constexpr const char* kProvenanceColumns =
    ", worker, run_seconds, core_version, build_flags, stored_at";
constexpr int kProvenanceColumnCount = 5;
constexpr const char* kTrialProvenanceColumns = ", run_seconds, provenance_id";
constexpr int kTrialProvenanceColumnCount = 2;

// The names in a comma-separated column list.
std::size_t column_count(const std::string& columns) {
  return static_cast<std::size_t>(std::count(columns.begin(), columns.end(), ',')) + 1;
}

std::string placeholders(std::size_t count) {
  std::string text = "?";
  for (std::size_t i = 1; i < count; ++i) text += ", ?";
  return text;
}

// Rows per INSERT statement on the storing path: one statement of many VALUES rows costs
// less per row than a statement per row (fewer steps, binds and resets, one B-tree
// cursor; bench/fleet_bench, README "What bounds a coordinator"). The environment variable
// BIKEOFC_INSERT_ROWS (1 to 512) chooses another count, 1 being the one-row path of old,
// for benchmarks that compare the two in one run; the stored rows are the same either way.
std::size_t rows_per_insert() {
  constexpr std::size_t fallback = 64;
  const char* text = std::getenv("BIKEOFC_INSERT_ROWS");
  if (!text || !*text) return fallback;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return *end == '\0' && value >= 1 && value <= 512 ? static_cast<std::size_t>(value) : fallback;
}

// "INSERT INTO table (columns) VALUES (?, ...), ... `tail`" with `rows` rows of `columns`.
std::string multi_row_insert(const std::string& head, std::size_t columns, std::size_t rows,
                             const char* tail) {
  const std::string row = "(" + placeholders(columns) + ")";
  std::string sql = head + " VALUES " + row;
  for (std::size_t i = 1; i < rows; ++i) sql += ", " + row;
  return sql + tail;
}

constexpr std::size_t kTrialColumns =
    4 + core::field_count<core::TrialResult> + kTrialProvenanceColumnCount;
constexpr std::size_t kStabilityColumns = 2 + core::field_count<core::DiscreteStability> +
                                          core::field_count<core::ContinuousStability> +
                                          kProvenanceColumnCount;

// The schema version that added trials.balance_metric and its aggregates.
constexpr std::int64_t kBalanceMetricSchemaVersion = 11;

// The schema version that moved the trials into trial_rows, `trials` becoming their view.
constexpr std::int64_t kTrialRowsSchemaVersion = 13;

// The table of trial rows in a file of `schema_version` (with its rowids, without provenance
// columns): trial_rows, or the trials table of a file read as it is.
std::string trial_table(std::int64_t schema_version) {
  return schema_version >= kTrialRowsSchemaVersion ? "trial_rows" : "trials";
}

// The TrialResult columns as a file of `schema_version` has them: an older file read as it
// is (read-only) has no balance_metric, which reads as NULL (absent).
std::string stored_trial_columns(std::int64_t schema_version) {
  std::string names = detail::column_names<core::TrialResult>();
  if (schema_version < kBalanceMetricSchemaVersion) {
    const std::string column = ", balance_metric";
    names.replace(names.find(column), column.size(), ", NULL");
  }
  return names;
}

std::string trial_insert_sql(std::size_t rows) {
  return multi_row_insert(
      "INSERT INTO trial_rows (experiment_id, point, trial, seed" +
          detail::column_names<core::TrialResult>() + kTrialProvenanceColumns + ")",
      kTrialColumns, rows, " ON CONFLICT (experiment_id, point, trial) DO NOTHING");
}

std::string stability_insert_sql(std::size_t rows) {
  return multi_row_insert(
      "INSERT INTO stability (experiment_id, point" +
          detail::column_names<core::DiscreteStability>() +
          detail::column_names<core::ContinuousStability>() + kProvenanceColumns + ")",
      kStabilityColumns, rows, " ON CONFLICT (experiment_id, point) DO NOTHING");
}

/// The INSERT statements of one result table: for one row, and for rows_per_insert() rows.
struct InsertSql {
  std::string one_row;
  std::string many_rows;
  std::size_t rows = 1;  // of many_rows
};

// The statements for `rows` rows per INSERT, made once per count (any thread's stores).
template <class MakeSql>
const InsertSql& inserts(std::map<std::size_t, InsertSql>& made, MakeSql make_sql) {
  static std::mutex mutex;
  const std::size_t rows = rows_per_insert();
  std::lock_guard lock(mutex);
  auto it = made.find(rows);
  if (it == made.end()) it = made.emplace(rows, InsertSql{make_sql(1), make_sql(rows), rows}).first;
  return it->second;  // std::map: stays where it is as others are added
}

const InsertSql& trial_inserts() {
  static std::map<std::size_t, InsertSql> made;
  return inserts(made, trial_insert_sql);
}

const InsertSql& stability_inserts() {
  static std::map<std::size_t, InsertSql> made;
  return inserts(made, stability_insert_sql);
}

// Adds newly stored rows (trials or stability analyses) to experiments.results_done, in the
// caller's transaction: cheaper than a per-row trigger.
void count_done(Connection& db,
                const std::vector<std::pair<std::int64_t, std::int64_t>>& added_by_experiment) {
  for (const auto& [experiment_id, added] : added_by_experiment) {
    if (added == 0) continue;
    auto count = db.cached("UPDATE experiments SET results_done = results_done + ? WHERE id = ?");
    count->bind(1, added);
    count->bind(2, experiment_id);
    count->step();
  }
}

}  // namespace

// Runs `body`; a StorageUnavailable from it is thrown again with `what` in front, so that the
// message says what was not stored.
template <typename Body>
auto saying_what_failed(const std::string& what, Body&& body) {
  try {
    return body();
  } catch (const StorageUnavailable& error) {
    throw StorageUnavailable(error.problem(), what + ": " + error.what());
  }
}

// Stores one sweep point (the parameter columns of points_insert_sql(), by the registry's
// getters: a shorthand's is what the point has in common, NaN, so NULL, when nothing; a
// parameter of the other controller's law is NULL).
void insert_point(Connection& db, const std::string& points_insert, std::int64_t experiment_id,
                  const spec::SweepPoint& point) {
  auto insert = db.cached(points_insert);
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

// Deletes an experiment that is accepting, with its points, kPointsPerTransaction at a time.
void delete_accepting_experiment(Connection& db, std::int64_t experiment_id) {
  std::int64_t last_point = -1;
  {
    auto max_point = db.cached("SELECT MAX(point) FROM points WHERE experiment_id = ?");
    max_point->bind(1, experiment_id);
    if (max_point->step() && !max_point->is_null(0)) last_point = max_point->column_int64(0);
  }
  for (std::int64_t begin = 0; begin <= last_point; begin += kPointsPerTransaction) {
    Transaction transaction(db);
    auto remove =
        db.cached("DELETE FROM points WHERE experiment_id = ? AND point >= ? AND point < ?");
    remove->bind(1, experiment_id);
    remove->bind(2, begin);
    remove->bind(3, begin + kPointsPerTransaction);
    remove->step();
    transaction.commit();
  }
  auto remove = db.cached("DELETE FROM experiments WHERE id = ? AND status = 'accepting'");
  remove->bind(1, experiment_id);
  remove->step();
}

struct ResultStore::Impl {
  Connection connection;
  bool read_only;
  std::int64_t schema_version = kResultSchemaVersion;
  std::string points_insert = points_insert_sql();

  Impl(const std::string& path, OpenMode mode)
      : connection(checked_path(path, mode), mode == OpenMode::read_only),
        read_only(mode == OpenMode::read_only) {
    // No busy_timeout: it would replace the connection's own bounded wait for another
    // process's lock (sqlite_connection.cpp, database_waits.hpp).
    connection.execute_script("PRAGMA foreign_keys = ON;");
    ensure_math_functions(connection);
    if (read_only) {
      // An older file is read as it is: migrating it would write.
      schema_version = check_version(detail::read_schema_versions(connection));
      return;
    }
    // WAL: readers (the CLI) never block the coordinator's writes. synchronous = NORMAL is
    // durable against a crash of the process; a power cut may lose the last transactions,
    // which are then simply run again.
    {
      auto mode_row = connection.cached("PRAGMA journal_mode = WAL");
      mode_row->step();
      const std::string journal = mode_row->column_text(0);
      if (journal != "wal" && path != ":memory:") {
        throw std::runtime_error("result database '" + path +
                                 "': cannot use WAL mode (journal_mode is " + journal + ")");
      }
    }
    // No journal_size_limit: the WAL keeps the size it reached, so on a full disk a small
    // write (set_status after a failed batch) reuses its frames instead of needing new space.
    // A checkpoint that finds no room for the database file to grow fails quietly (the
    // automatic one) and loses nothing: the rows stay in the WAL (tests/storage/disk_full_test).
    connection.execute_script("PRAGMA synchronous = NORMAL; PRAGMA cache_size = -65536;");
    detail::migrate_to_current(connection);  // a no-op for a new file or a current one
    // Two processes may open a new file at once: the immediate transaction serialises them
    // and the second sees the first one's schema.
    Transaction transaction(connection);
    const detail::SchemaVersions found = detail::read_schema_versions(connection);
    if (found.version == 0) {
      auto tables = connection.cached("SELECT COUNT(*) FROM sqlite_schema");
      tables->step();
      if (tables->column_int64(0) != 0) {
        throw std::runtime_error("'" + path +
                                 "' is an SQLite database but not a bikeofc one "
                                 "(it has tables but no schema version)");
      }
      connection.execute_script(detail::results_schema_sql());
      if (user_version() != kResultSchemaVersion) {
        throw std::logic_error("schemas/results.sql stamps user_version " +
                               std::to_string(user_version()) + ", not kResultSchemaVersion " +
                               std::to_string(kResultSchemaVersion));
      }
    } else {
      schema_version = check_version(found);
      if (schema_version < kResultSchemaVersion) {
        throw std::logic_error("result database '" + path + "' of schema version " +
                               std::to_string(schema_version) + " was not migrated");
      }
      // A parameter added to the registry since the file was made gets its column (NULL
      // in the rows already stored). A newer file's schema is its writer's: left alone.
      if (schema_version == kResultSchemaVersion)
        detail::add_missing_point_parameter_columns(connection);
    }
    transaction.commit();
  }

  static const std::string& checked_path(const std::string& path, OpenMode mode) {
    if (mode == OpenMode::read_only && !std::filesystem::exists(path)) {
      throw std::runtime_error("result database '" + path + "' does not exist");
    }
    return path;
  }

  std::int64_t user_version() {
    auto row = connection.cached("PRAGMA user_version");
    row->step();
    return row->column_int64(0);
  }

  // The version the file is read as. @throws std::runtime_error if this build cannot open it.
  std::int64_t check_version(const detail::SchemaVersions& found) {
    if (auto reason = detail::unreadable_reason(connection.path(), found))
      throw std::runtime_error(*reason);
    return found.version;
  }

  void require_writable(const char* what) {
    if (read_only) {
      throw std::logic_error(std::string(what) + " on a result database opened read-only");
    }
  }
};

ResultStore::ResultStore(const std::string& path) : ResultStore(path, OpenMode::read_write) {}

ResultStore::ResultStore(const std::string& path, OpenMode mode)
    : impl_(std::make_unique<Impl>(path, mode)) {}

ResultStore::~ResultStore() = default;

std::int64_t ResultStore::create_experiment(const spec::ExperimentSpec& experiment,
                                            std::string_view core_version,
                                            const PointProgress& progress) {
  impl_->require_writable("create_experiment");
  Connection& db = impl_->connection;
  const std::string now = utc_now();
  const std::int64_t id =
      saying_what_failed("cannot store experiment \"" + experiment.name + "\"", [&] {
        Transaction transaction(db);
        auto insert = db.cached(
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
        const std::int64_t new_id = db.last_insert_id();
        transaction.commit();
        return new_id;
      });
  try {
    saying_what_failed("cannot store the points of experiment " + std::to_string(id), [&] {
      const std::int64_t total = experiment.point_count();
      for (std::int64_t begin = 0; begin < total; begin += kPointsPerTransaction) {
        const std::int64_t end = std::min(total, begin + kPointsPerTransaction);
        Transaction transaction(db);
        for (std::int64_t index = begin; index < end; ++index) {
          insert_point(db, impl_->points_insert, id, experiment.point(index));
        }
        transaction.commit();
        if (progress && !progress(end, total)) {
          throw ExperimentCreationStopped("creating experiment \"" + experiment.name +
                                          "\" was stopped after " + std::to_string(end) + " of " +
                                          std::to_string(total) + " points");
        }
      }
      // Acknowledged from here on. updated_at stays the creation time.
      auto queue = db.cached("UPDATE experiments SET status = 'queued' WHERE id = ?");
      queue->bind(1, id);
      queue->step();
    });
  } catch (...) {
    try {
      delete_accepting_experiment(db, id);
    } catch (const std::exception&) {
      // Left accepting (e.g. the disk is still full): never resumed; discard_accepting()
      // removes it at the next start.
    }
    throw;
  }
  return id;
}

std::int64_t ResultStore::discard_accepting() {
  impl_->require_writable("discard_accepting");
  Connection& db = impl_->connection;
  std::vector<std::int64_t> ids;
  {
    auto select = db.cached("SELECT id FROM experiments WHERE status = 'accepting' ORDER BY id");
    while (select->step()) ids.push_back(select->column_int64(0));
  }
  saying_what_failed("cannot discard experiments left accepting", [&] {
    for (const std::int64_t id : ids) delete_accepting_experiment(db, id);
  });
  return static_cast<std::int64_t>(ids.size());
}

// Stores a batch of result rows (StoredTrial or StoredStability) in one transaction with
// `sql`: `bind_record` binds a row's key and record columns from `index` on, then
// `bind_provenance` its provenance columns (ProvenanceColumns, or TrialProvenanceIds made by
// `make_provenance` from the connection and the batch's stored_at); a row already stored is
// ignored (the statements' ON CONFLICT). Runs of sql.rows rows of one experiment go in one
// statement, the rest one by one, in the batch's order (so rowids are as row-by-row inserts
// give them). The rows newly stored are added to their experiments' results_done. `batch`
// names the batch ("3 trials") and `name_row` a row, for the errors.
template <class Row, class BindRecord, class MakeProvenance, class NameRow>
std::int64_t insert_results(Connection& db, std::span<const Row> rows, const InsertSql& sql,
                            const std::string& batch, BindRecord bind_record,
                            MakeProvenance make_provenance, NameRow name_row) {
  if (rows.empty()) return 0;
  const std::string now = utc_now();
  std::int64_t stored = 0;
  std::vector<std::pair<std::int64_t, std::int64_t>> new_rows;  // (experiment, rows stored)
  // The strings outlive each step (the rows and `now` are the caller's), so SQLite need
  // not copy them; the one-row path of old (sql.rows 1, kept for benchmarks) copies them.
  // A trial's provenance row is inserted as its row is bound, in the batch's transaction.
  auto bind_provenance = make_provenance(db, ProvenanceColumns{now, sql.rows == 1});
  const auto bind_row = [&](detail::Statement& insert, int& index, const Row& row) {
    bind_record(insert, index, row);
    bind_provenance(insert, index, row);
  };
  const auto count = [&](std::int64_t experiment_id, std::int64_t added) {
    stored += added;
    if (added == 0) return;
    // Batches are usually of one experiment: count runs of the same id.
    if (new_rows.empty() || new_rows.back().first != experiment_id) {
      new_rows.emplace_back(experiment_id, 0);
    }
    new_rows.back().second += added;
  };
  return saying_what_failed("cannot store " + batch + " (nothing of the batch stored)", [&] {
    Transaction transaction(db);
    auto one = db.cached(sql.one_row);
    const auto insert_one = [&](const Row& row) {
      int index = 1;
      bind_row(*one, index, row);
      try {
        one->step();
      } catch (const StorageUnavailable&) {
        throw;  // saying_what_failed names the batch
      } catch (const std::runtime_error& error) {
        throw std::runtime_error("cannot store " + name_row(row) + ": " + error.what() +
                                 " (unknown experiment or point?); nothing of the batch stored");
      }
      count(row.experiment_id, db.changes());
      one->reset();
    };
    auto many = db.cached(sql.many_rows);  // the same statement as `one` when sql.rows is 1
    std::size_t next = 0;
    while (next < rows.size()) {
      // A run of sql.rows rows of one experiment, if there is one here.
      std::size_t end = next + 1;
      while (end < rows.size() && end - next < sql.rows &&
             rows[end].experiment_id == rows[next].experiment_id) {
        ++end;
      }
      if (sql.rows > 1 && end - next == sql.rows) {
        int index = 1;
        for (std::size_t i = next; i < end; ++i) bind_row(*many, index, rows[i]);
        bool failed = false;
        try {
          many->step();
        } catch (const StorageUnavailable&) {
          throw;
        } catch (const std::runtime_error&) {
          failed = true;  // the statement changed nothing: find the row one by one
        }
        many->reset();
        if (!failed) {
          count(rows[next].experiment_id, db.changes());
          next = end;
          continue;
        }
      }
      for (std::size_t i = next; i < end; ++i) insert_one(rows[i]);
      next = end;
    }
    count_done(db, new_rows);
    transaction.commit();
    return stored;
  });
}

std::int64_t ResultStore::insert_trials(std::span<const StoredTrial> trials) {
  impl_->require_writable("insert_trials");
  const auto name_trial = [](const StoredTrial& trial) {
    return "trial (experiment " + std::to_string(trial.experiment_id) + ", point " +
           std::to_string(trial.point) + ", trial " + std::to_string(trial.trial) + ")";
  };
  // Rows are bound inside the batch's transaction: so is the check of their points.
  detail::KnownTrialPoints points(impl_->connection);
  return insert_results(
      impl_->connection, trials, trial_inserts(), std::to_string(trials.size()) + " trials",
      [&](detail::Statement& insert, int& index, const StoredTrial& trial) {
        points.require(trial, name_trial);
        insert.bind(index++, trial.experiment_id);
        insert.bind(index++, trial.point);
        insert.bind(index++, trial.trial);
        // Two's complement, read back exactly.
        insert.bind(index++, static_cast<std::int64_t>(trial.seed));
        detail::bind_fields(insert, index, trial.result);
      },
      [](Connection& db, const ProvenanceColumns& columns) {
        return TrialProvenanceIds(db, columns.now);
      },
      name_trial);
}

std::int64_t ResultStore::insert_stability(std::span<const StoredStability> rows) {
  impl_->require_writable("insert_stability");
  return insert_results(
      impl_->connection, rows, stability_inserts(),
      std::to_string(rows.size()) + " stability analyses",
      [](detail::Statement& insert, int& index, const StoredStability& row) {
        insert.bind(index++, row.experiment_id);
        insert.bind(index++, row.point);
        detail::bind_fields(insert, index, row.stability.sampled);
        if (row.stability.continuous) {
          detail::bind_fields(insert, index, *row.stability.continuous);
        } else {
          detail::bind_absent_fields<core::ContinuousStability>(insert, index);  // an OFC point
        }
      },
      [](Connection&, const ProvenanceColumns& columns) { return columns; },
      [](const StoredStability& row) {
        return "the stability of experiment " + std::to_string(row.experiment_id) + " point " +
               std::to_string(row.point);
      });
}

namespace {

// The schema version that added trial_blocks ("store": "summary").
constexpr std::int64_t kTrialBlocksSchemaVersion = 12;

// trial_blocks' columns from its first trial on, in table order: the counts and bitmaps, then
// each measure's five (BIKEOFC_SUMMARY_MEASURES' order); run_seconds is a provenance column.
std::string block_columns() {
  std::string names = "first_trial, trials, skids, falls, skid_bits, fell_bits";
#define BIKEOFC_MEASURE_COLUMNS(member, set)                            \
  for (const char* part : {"_count", "_mean", "_m2", "_min", "_max"}) { \
    names += std::string(", ") + #member + part;                        \
  }
  BIKEOFC_SUMMARY_MEASURES(BIKEOFC_MEASURE_COLUMNS)
#undef BIKEOFC_MEASURE_COLUMNS
  return names;
}

void bind_block(detail::Statement& insert, int& index, const core::TrialBlockSummary& block) {
  insert.bind(index++, block.first_trial);
  insert.bind(index++, std::int64_t{block.trials});
  insert.bind(index++, std::int64_t{block.skids});
  insert.bind(index++, std::int64_t{block.falls});
  // Two's complement, read back exactly.
  insert.bind(index++, static_cast<std::int64_t>(block.skid_bits));
  insert.bind(index++, static_cast<std::int64_t>(block.fell_bits));
#define BIKEOFC_BIND_MEASURE(member, set)   \
  insert.bind(index++, block.member.count); \
  insert.bind(index++, block.member.mean);  \
  insert.bind(index++, block.member.m2);    \
  insert.bind(index++, block.member.min);   \
  insert.bind(index++, block.member.max);
  BIKEOFC_SUMMARY_MEASURES(BIKEOFC_BIND_MEASURE)
#undef BIKEOFC_BIND_MEASURE
}

core::TrialBlockSummary read_block(const detail::Statement& select, int& column) {
  core::TrialBlockSummary block;
  block.first_trial = select.column_int64(column++);
  block.trials = static_cast<std::int32_t>(select.column_int64(column++));
  block.skids = static_cast<std::int32_t>(select.column_int64(column++));
  block.falls = static_cast<std::int32_t>(select.column_int64(column++));
  block.skid_bits = static_cast<std::uint64_t>(select.column_int64(column++));
  block.fell_bits = static_cast<std::uint64_t>(select.column_int64(column++));
#define BIKEOFC_READ_MEASURE(member, set)             \
  block.member.count = select.column_int64(column++); \
  block.member.mean = select.column_double(column++); \
  block.member.m2 = select.column_double(column++);   \
  block.member.min = select.column_double(column++);  \
  block.member.max = select.column_double(column++);
  BIKEOFC_SUMMARY_MEASURES(BIKEOFC_READ_MEASURE)
#undef BIKEOFC_READ_MEASURE
  return block;
}

}  // namespace

std::int64_t ResultStore::insert_trial_blocks(std::span<const StoredTrialBlock> rows) {
  impl_->require_writable("insert_trial_blocks");
  if (rows.empty()) return 0;
  // A statement per block: blocks are 64 times fewer than trial rows, and each row's
  // change tells whether its trials are new (a block stored before is ignored).
  static const std::string columns =
      "experiment_id, point, " + block_columns() + kProvenanceColumns;
  static const std::string sql = "INSERT INTO trial_blocks (" + columns + ") VALUES (" +
                                 placeholders(column_count(columns)) +
                                 ") ON CONFLICT (experiment_id, point, first_trial) DO NOTHING";
  Connection& db = impl_->connection;
  const std::string now = utc_now();
  return saying_what_failed(
      "cannot store " + std::to_string(rows.size()) +
          " summary blocks (nothing of the batch "
          "stored)",
      [&] {
        Transaction transaction(db);
        auto insert = db.cached(sql);
        std::int64_t stored = 0;
        std::vector<std::pair<std::int64_t, std::int64_t>> new_trials;  // (experiment, trials)
        for (const StoredTrialBlock& row : rows) {
          int index = 1;
          insert->bind(index++, row.experiment_id);
          insert->bind(index++, row.point);
          bind_block(*insert, index, row.block);
          insert->bind(index++, row.worker);
          insert->bind(index++, row.block.run_seconds);
          insert->bind(index++, row.core_version);
          insert->bind(index++, row.build_flags);
          insert->bind(index++, now);
          try {
            insert->step();
          } catch (const StorageUnavailable&) {
            throw;
          } catch (const std::runtime_error& error) {
            throw std::runtime_error(
                "cannot store the summary of trials " + std::to_string(row.block.first_trial) +
                "+" + std::to_string(row.block.trials) + " (experiment " +
                std::to_string(row.experiment_id) + ", point " + std::to_string(row.point) + "): " +
                error.what() + " (unknown experiment or point?); nothing of the batch stored");
          }
          if (db.changes() > 0) {
            stored += row.block.trials;
            if (new_trials.empty() || new_trials.back().first != row.experiment_id)
              new_trials.emplace_back(row.experiment_id, 0);
            new_trials.back().second += row.block.trials;
          }
          insert->reset();
        }
        count_done(db, new_trials);
        transaction.commit();
        return stored;
      });
}

std::vector<StoredTrialBlock> ResultStore::trial_blocks(std::int64_t experiment_id,
                                                        std::optional<std::int64_t> point) {
  std::vector<StoredTrialBlock> rows;
  if (impl_->schema_version < kTrialBlocksSchemaVersion) return rows;
  auto select = impl_->connection.cached(
      "SELECT experiment_id, point, " + block_columns() +
      ", worker, run_seconds, core_version, build_flags FROM trial_blocks "
      "WHERE experiment_id = ?1 AND (?2 IS NULL OR point = ?2) ORDER BY point, first_trial");
  select->bind(1, experiment_id);
  if (point) {
    select->bind(2, *point);
  } else {
    select->bind_null(2);
  }
  while (select->step()) {
    StoredTrialBlock row;
    row.experiment_id = select->column_int64(0);
    row.point = select->column_int64(1);
    int column = 2;
    row.block = read_block(*select, column);
    row.worker = select->column_text(column++);
    row.block.run_seconds = select->column_double(column++);
    row.core_version = select->column_text(column++);
    row.build_flags = select->column_text(column++);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<PointStabilityRow> ResultStore::point_stabilities(std::int64_t experiment_id) {
  std::vector<PointStabilityRow> out;
  static const std::string sql = "SELECT p.point, p.values_json, s.point IS NOT NULL" +
                                 detail::column_names<core::DiscreteStability>("s.") +
                                 detail::column_names<core::ContinuousStability>("s.") +
                                 " FROM points p LEFT JOIN stability s ON s.experiment_id = "
                                 "p.experiment_id AND s.point = p.point "
                                 "WHERE p.experiment_id = ? ORDER BY p.point";
  auto select = impl_->connection.cached(sql);
  select->bind(1, experiment_id);
  while (select->step()) {
    PointStabilityRow row;
    row.point = select->column_int64(0);
    row.values = json::parse(select->column_text(1));
    if (select->column_int64(2) != 0) {
      core::PointStability a;
      int column = 3;
      detail::read_fields(*select, column, a.sampled);
      a.continuous = detail::read_optional_fields<core::ContinuousStability>(*select, column);
      row.stability = a;
    }
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<std::pair<std::int64_t, core::PointStability>> ResultStore::stored_analyses(
    std::int64_t experiment_id) {
  std::vector<std::pair<std::int64_t, core::PointStability>> out;
  static const std::string sql = "SELECT s.point" +
                                 detail::column_names<core::DiscreteStability>("s.") +
                                 detail::column_names<core::ContinuousStability>("s.") +
                                 " FROM stability s WHERE s.experiment_id = ? ORDER BY s.point";
  auto select = impl_->connection.cached(sql);
  select->bind(1, experiment_id);
  while (select->step()) {
    core::PointStability a;
    int column = 1;
    detail::read_fields(*select, column, a.sampled);
    a.continuous = detail::read_optional_fields<core::ContinuousStability>(*select, column);
    out.emplace_back(select->column_int64(0), a);
  }
  return out;
}

void ResultStore::record_failed_job(std::int64_t experiment_id, std::int64_t point,
                                    std::int64_t first_trial, std::int64_t count,
                                    std::string_view error) {
  impl_->require_writable("record_failed_job");
  Connection& db = impl_->connection;
  const std::string now = utc_now();
  saying_what_failed(
      "cannot record a failed job of experiment " + std::to_string(experiment_id), [&] {
        Transaction transaction(db);
        {
          auto insert = db.cached(
              "INSERT INTO failed_jobs (experiment_id, point, first_trial, count, error, "
              "failed_at) "
              "VALUES (?, ?, ?, ?, ?, ?) ON CONFLICT (experiment_id, point, first_trial) DO UPDATE "
              "SET count = excluded.count, error = excluded.error, failed_at = excluded.failed_at");
          insert->bind(1, experiment_id);
          insert->bind(2, point);
          insert->bind(3, first_trial);
          insert->bind(4, count);
          insert->bind(5, error);
          insert->bind(6, now);
          insert->step();
        }
        {
          auto touch = db.cached("UPDATE experiments SET updated_at = ? WHERE id = ?");
          touch->bind(1, now);
          touch->bind(2, experiment_id);
          touch->step();
        }
        transaction.commit();
      });
}

std::int64_t ResultStore::count_resume_attempt(std::int64_t experiment_id) {
  impl_->require_writable("count_resume_attempt");
  std::int64_t attempts = 0;
  saying_what_failed("cannot count a resumption of experiment " + std::to_string(experiment_id),
                     [&] {
                       Transaction transaction(impl_->connection);
                       // A file made before the table was added to results.sql gets it now.
                       impl_->connection.execute_script(
                           "CREATE TABLE IF NOT EXISTS resume_attempts ("
                           "experiment_id INTEGER PRIMARY KEY REFERENCES experiments (id) "
                           "ON DELETE CASCADE, attempts INTEGER NOT NULL CHECK (attempts >= 1), "
                           "last_at TEXT NOT NULL)");
                       auto upsert = impl_->connection.cached(
                           "INSERT INTO resume_attempts (experiment_id, attempts, last_at) "
                           "VALUES (?, 1, ?) ON CONFLICT (experiment_id) DO UPDATE SET "
                           "attempts = attempts + 1, last_at = excluded.last_at "
                           "RETURNING attempts");
                       upsert->bind(1, experiment_id);
                       upsert->bind(2, utc_now());
                       if (upsert->step()) attempts = upsert->column_int64(0);
                       while (upsert->step()) {
                       }
                       transaction.commit();
                     });
  return attempts;
}

void ResultStore::clear_resume_attempts(std::int64_t experiment_id) {
  impl_->require_writable("clear_resume_attempts");
  saying_what_failed(
      "cannot clear the resumptions of experiment " + std::to_string(experiment_id), [&] {
        auto remove =
            impl_->connection.cached("DELETE FROM resume_attempts WHERE experiment_id = ?");
        remove->bind(1, experiment_id);
        remove->step();
      });
}

void ResultStore::set_status(std::int64_t experiment_id, ExperimentStatus status,
                             std::string_view message) {
  impl_->require_writable("set_status");
  if (status == ExperimentStatus::interrupted) {
    throw std::logic_error("set_status: \"interrupted\" is never stored (reported_status)");
  }
  saying_what_failed(
      "cannot set experiment " + std::to_string(experiment_id) + " " +
          std::string(to_string(status)),
      [&] {
        Transaction transaction(impl_->connection);
        auto update = impl_->connection.cached(
            "UPDATE experiments SET status = ?, status_message = ?, updated_at = ? WHERE id = ?");
        update->bind(1, to_string(status));
        update->bind(2, message);
        update->bind(3, utc_now());
        update->bind(4, experiment_id);
        update->step();
        transaction.commit();
      });
  if (impl_->connection.changes() == 0) {
    throw std::runtime_error("no experiment " + std::to_string(experiment_id));
  }
}

std::vector<ExperimentRow> ResultStore::experiments() {
  std::vector<ExperimentRow> rows;
  auto select =
      impl_->connection.cached(experiment_columns(impl_->schema_version) + " ORDER BY e.id");
  while (select->step()) {
    rows.push_back(read_experiment(select));
    read_adaptive_progress(impl_->connection, impl_->schema_version, rows.back());
  }
  return rows;
}

std::optional<ExperimentRow> ResultStore::experiment(std::int64_t id) {
  auto select =
      impl_->connection.cached(experiment_columns(impl_->schema_version) + " WHERE e.id = ?");
  select->bind(1, id);
  if (!select->step()) return std::nullopt;
  ExperimentRow row = read_experiment(select);
  read_adaptive_progress(impl_->connection, impl_->schema_version, row);
  return row;
}

std::vector<ExperimentRow> ResultStore::reported_experiments() {
  std::vector<ExperimentRow> rows = experiments();
  const bool open = coordinator_open();
  for (ExperimentRow& row : rows) row.status = reported_status(row.status, row.results_done, open);
  return rows;
}

std::optional<ExperimentRow> ResultStore::reported_experiment(std::int64_t id) {
  std::optional<ExperimentRow> row = experiment(id);
  if (row) row->status = reported_status(row->status, row->results_done, coordinator_open());
  return row;
}

bool ResultStore::coordinator_open() {
  const std::string& path = impl_->connection.path();
  if (path.empty() || path == ":memory:") return true;  // nothing to ask: as stored
  return DatabaseLock::held(path).value_or(true);       // unknown: as stored
}

std::optional<ExperimentRow> ResultStore::latest_experiment_with_hash(
    std::string_view spec_hash, std::string_view core_version) {
  auto select = impl_->connection.cached(
      experiment_columns(impl_->schema_version) +
      " WHERE e.spec_hash = ? AND e.core_version = ? AND e.status != 'accepting' "
      "ORDER BY e.id DESC LIMIT 1");
  select->bind(1, spec_hash);
  select->bind(2, core_version);
  if (!select->step()) return std::nullopt;
  ExperimentRow row = read_experiment(select);
  while (select->step()) {
  }
  read_adaptive_progress(impl_->connection, impl_->schema_version, row);
  return row;
}

ResultStore::SameSpec ResultStore::same_spec(std::string_view spec_hash,
                                             std::string_view core_version) {
  SameSpec same;
  if (auto latest = latest_experiment_with_hash(spec_hash, core_version);
      latest && latest->status == ExperimentStatus::done) {
    same.done = std::move(latest);
    return same;
  }
  same.unfinished = unfinished_experiment_with_hash(spec_hash, core_version);
  return same;
}

std::optional<ExperimentRow> ResultStore::unfinished_experiment_with_hash(
    std::string_view spec_hash, std::string_view core_version) {
  // Newest first; the statuses are checked here, with is_resumable, so that they are listed once.
  auto select =
      impl_->connection.cached(experiment_columns(impl_->schema_version) +
                               " WHERE e.spec_hash = ? AND e.core_version = ? ORDER BY e.id DESC");
  select->bind(1, spec_hash);
  select->bind(2, core_version);
  while (select->step()) {
    ExperimentRow row = read_experiment(select);
    if (!is_resumable(row.status)) continue;
    read_adaptive_progress(impl_->connection, impl_->schema_version, row);
    return row;
  }
  return std::nullopt;
}

std::vector<FailedJob> ResultStore::failed_jobs(std::int64_t experiment_id) {
  std::vector<FailedJob> jobs;
  // A job whose results a resumed run has stored since is history, not a failure: left out.
  static const std::string sql =
      "SELECT f.point, f.first_trial, f.count, f.error, f.failed_at FROM failed_jobs f "
      "JOIN experiments e ON e.id = f.experiment_id WHERE f.experiment_id = ? AND f.count > " +
      failed_job_stored_sql("e.kind") + " ORDER BY f.point, f.first_trial";
  auto select = impl_->connection.cached(sql);
  select->bind(1, experiment_id);
  while (select->step()) {
    jobs.push_back({select->column_int64(0), select->column_int64(1), select->column_int64(2),
                    select->column_text(3), select->column_text(4)});
  }
  return jobs;
}

std::vector<std::pair<std::int64_t, std::int64_t>> ResultStore::stored_trial_keys(
    std::int64_t experiment_id) {
  return stored_trial_keys(experiment_id, 0, std::numeric_limits<std::int64_t>::max());
}

std::vector<std::pair<std::int64_t, std::int64_t>> ResultStore::stored_trial_keys(
    std::int64_t experiment_id, std::int64_t point_begin, std::int64_t point_end) {
  std::vector<std::pair<std::int64_t, std::int64_t>> keys;
  auto select = impl_->connection.cached(
      "SELECT point, trial FROM " + trial_table(impl_->schema_version) +
      " WHERE experiment_id = ? AND point >= ? AND point < ? ORDER BY point, trial");
  select->bind(1, experiment_id);
  select->bind(2, point_begin);
  select->bind(3, point_end);
  while (select->step()) keys.emplace_back(select->column_int64(0), select->column_int64(1));
  if (!keys.empty() || impl_->schema_version < kTrialBlocksSchemaVersion) return keys;
  // A summary experiment (it has rows in one table only): its blocks' trials.
  auto blocks = impl_->connection.cached(
      "SELECT point, first_trial, trials FROM trial_blocks WHERE experiment_id = ? AND point >= ? "
      "AND point < ? ORDER BY point, first_trial");
  blocks->bind(1, experiment_id);
  blocks->bind(2, point_begin);
  blocks->bind(3, point_end);
  while (blocks->step()) {
    const std::int64_t point = blocks->column_int64(0);
    const std::int64_t first = blocks->column_int64(1);
    const std::int64_t count = blocks->column_int64(2);
    for (std::int64_t trial = first; trial < first + count; ++trial)
      keys.emplace_back(point, trial);
  }
  return keys;
}

std::vector<std::int64_t> ResultStore::analysed_points(std::int64_t experiment_id,
                                                       std::int64_t point_begin,
                                                       std::int64_t point_end) {
  std::vector<std::int64_t> points;
  auto select = impl_->connection.cached(
      "SELECT point FROM stability WHERE experiment_id = ? AND point >= ? AND point < ? "
      "ORDER BY point");
  select->bind(1, experiment_id);
  select->bind(2, point_begin);
  select->bind(3, point_end);
  while (select->step()) points.push_back(select->column_int64(0));
  return points;
}

std::vector<PointSummary> ResultStore::point_summaries(std::int64_t experiment_id) {
  // The aggregates are computed once, by the point_summary view that users query too; only
  // the balance metric's t interval, which needs Student's quantile, is computed here.
  std::vector<PointSummary> summaries;
  auto select = impl_->connection.cached(
      std::string("SELECT point, values_json, trials, skids, skid_pct, skid_ci_low, skid_ci_high, "
                  "steady_trials, "
                  "rms_cog_lean_mean, rms_cog_lean_sd, max_curvature_mean, max_curvature_sd, "
                  "max_steer_rate_mean, ") +
      (impl_->schema_version >= kBalanceMetricSchemaVersion
           ? "balance_metric_trials, balance_metric_mean, balance_metric_sd "
           : "0, NULL, NULL ") +
      "FROM point_summary WHERE experiment_id = ? ORDER BY point");
  select->bind(1, experiment_id);
  while (select->step()) {
    PointSummary s;
    s.point = select->column_int64(0);
    s.values = json::parse(select->column_text(1));
    s.trials = select->column_int64(2);
    s.skids = select->column_int64(3);
    s.skid_pct = select->column_double(4);  // NULL (no trials) reads as NaN
    s.skid_ci_low = select->column_double(5);
    s.skid_ci_high = select->column_double(6);
    s.steady_trials = select->column_int64(7);
    s.rms_cog_lean_mean = select->column_double(8);
    s.rms_cog_lean_sd = select->column_double(9);
    s.max_curvature_mean = select->column_double(10);
    s.max_curvature_sd = select->column_double(11);
    s.max_steer_rate_mean = select->column_double(12);
    s.balance_metric_trials = select->column_int64(13);
    s.balance_metric_mean = select->column_double(14);
    s.balance_metric_sd = select->column_double(15);
    s.balance_metric_ci_low = s.balance_metric_ci_high = std::numeric_limits<double>::quiet_NaN();
    if (s.balance_metric_trials >= 2) {
      const double n = static_cast<double>(s.balance_metric_trials);
      const double half =
          analysis::student_t_quantile(0.975, n - 1.0) * s.balance_metric_sd / std::sqrt(n);
      s.balance_metric_ci_low = s.balance_metric_mean - half;
      s.balance_metric_ci_high = s.balance_metric_mean + half;
    }
    summaries.push_back(std::move(s));
  }
  return summaries;
}

std::vector<StoredTrial> ResultStore::trials(std::int64_t experiment_id,
                                             std::optional<std::int64_t> point) {
  std::vector<StoredTrial> rows;
  const std::string sql = "SELECT experiment_id, point, trial, seed" +
                          stored_trial_columns(impl_->schema_version) +
                          ", worker, run_seconds, core_version, build_flags FROM trials "
                          "WHERE experiment_id = ?1 AND (?2 IS NULL OR point = ?2) "
                          "ORDER BY point, trial";
  auto select = impl_->connection.cached(sql);
  select->bind(1, experiment_id);
  if (point) {
    select->bind(2, *point);
  } else {
    select->bind_null(2);
  }
  while (select->step()) {
    StoredTrial t;
    t.experiment_id = select->column_int64(0);
    t.point = select->column_int64(1);
    t.trial = select->column_int64(2);
    t.seed = static_cast<std::uint64_t>(select->column_int64(3));
    int column = 4;
    detail::read_fields(*select, column, t.result);
    t.worker = select->column_text(column++);
    t.run_seconds = select->column_double(column++);
    t.core_version = select->column_text(column++);
    t.build_flags = select->column_text(column++);
    rows.push_back(std::move(t));
  }
  return rows;
}

std::vector<TrialOutcomeKey> ResultStore::trial_outcomes(std::int64_t experiment_id) {
  std::vector<TrialOutcomeKey> outcomes;
  auto select = impl_->connection.cached("SELECT point, trial, skid FROM " +
                                         trial_table(impl_->schema_version) +
                                         " WHERE experiment_id = ? ORDER BY point, trial");
  select->bind(1, experiment_id);
  while (select->step()) {
    outcomes.push_back(
        {select->column_int64(0), select->column_int64(1), select->column_int64(2) != 0});
  }
  return outcomes;
}

std::vector<TrialOutcomeKey> ResultStore::trial_outcomes_after(std::int64_t experiment_id,
                                                               std::int64_t* after) {
  std::vector<TrialOutcomeKey> outcomes;
  // "+experiment_id" keeps SQLite off the primary key's index: the rowid range is the
  // trials stored since, of every experiment, fewer than this experiment's all.
  auto select = impl_->connection.cached("SELECT rowid, point, trial, skid FROM " +
                                         trial_table(impl_->schema_version) +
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

void ResultStore::store_thresholds(std::span<const StoredThreshold> rows) {
  impl_->require_writable("store_thresholds");
  if (rows.empty()) return;
  Connection& db = impl_->connection;
  saying_what_failed(
      "cannot store the thresholds of experiment " + std::to_string(rows.front().experiment_id),
      [&] {
        Transaction transaction(db);
        auto insert = db.cached(
            "INSERT OR REPLACE INTO thresholds (experiment_id, grid_point, edge, values_json, "
            "status, estimate, interval_low, interval_high, credibility, trials, skids, rounds, "
            "curve_threshold, curve_slope, curve_lapse) "
            "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
        for (const StoredThreshold& row : rows) {
          insert->reset();
          insert->bind(1, row.experiment_id);
          insert->bind(2, row.grid_point);
          insert->bind(3, std::string_view(row.edge));
          insert->bind(4, std::string_view(row.values.dump()));
          insert->bind(5, std::string_view(row.status));
          insert->bind(6, row.estimate);
          insert->bind(7, row.interval_low);
          insert->bind(8, row.interval_high);
          insert->bind(9, row.credibility);
          insert->bind(10, row.trials);
          insert->bind(11, row.skids);
          insert->bind(12, row.rounds);
          insert->bind(13, row.curve_threshold);
          insert->bind(14, row.curve_slope);
          insert->bind(15, row.curve_lapse);
          insert->step();
        }
        transaction.commit();
      });
}

std::vector<StoredThreshold> ResultStore::thresholds(std::int64_t experiment_id) {
  std::vector<StoredThreshold> rows;
  auto select = impl_->connection.cached(
      "SELECT grid_point, edge, values_json, status, estimate, interval_low, interval_high, "
      "credibility, trials, skids, rounds, curve_threshold, curve_slope, curve_lapse "
      "FROM thresholds WHERE experiment_id = ? "
      "ORDER BY grid_point, CASE edge WHEN 'upper' THEN 1 ELSE 0 END");
  select->bind(1, experiment_id);
  while (select->step()) {
    StoredThreshold row;
    row.experiment_id = experiment_id;
    row.grid_point = select->column_int64(0);
    row.edge = select->column_text(1);
    row.values = nlohmann::json::parse(select->column_text(2));
    row.status = select->column_text(3);
    row.estimate = select->column_double(4);
    row.interval_low = select->column_double(5);
    row.interval_high = select->column_double(6);
    row.credibility = select->column_double(7);
    row.trials = select->column_int64(8);
    row.skids = select->column_int64(9);
    row.rounds = select->column_int64(10);
    row.curve_threshold = select->column_double(11);
    row.curve_slope = select->column_double(12);
    row.curve_lapse = select->column_double(13);
    rows.push_back(std::move(row));
  }
  return rows;
}

void ResultStore::store_boundaries(std::span<const StoredBoundary> rows) {
  impl_->require_writable("store_boundaries");
  if (rows.empty()) return;
  Connection& db = impl_->connection;
  saying_what_failed(
      "cannot store the boundaries of experiment " + std::to_string(rows.front().experiment_id),
      [&] {
        Transaction transaction(db);
        auto insert = db.cached(
            "INSERT OR REPLACE INTO boundaries (experiment_id, grid_point, values_json, status, "
            "level, evaluations, lattice_points, stable_fraction, polylines_json) "
            "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
        for (const StoredBoundary& row : rows) {
          insert->reset();
          insert->bind(1, row.experiment_id);
          insert->bind(2, row.grid_point);
          insert->bind(3, std::string_view(row.values.dump()));
          insert->bind(4, std::string_view(row.status));
          insert->bind(5, row.level);
          insert->bind(6, row.evaluations);
          insert->bind(7, row.lattice_points);
          insert->bind(8, row.stable_fraction);
          // 17 significant digits (nlohmann's dump), so the polylines read back bit for bit.
          insert->bind(9, std::string_view(nlohmann::json(row.polylines).dump()));
          insert->step();
        }
        transaction.commit();
      });
}

std::vector<StoredBoundary> ResultStore::boundaries(std::int64_t experiment_id) {
  std::vector<StoredBoundary> rows;
  auto select = impl_->connection.cached(
      "SELECT grid_point, values_json, status, level, evaluations, lattice_points, "
      "stable_fraction, polylines_json FROM boundaries WHERE experiment_id = ? "
      "ORDER BY grid_point");
  select->bind(1, experiment_id);
  while (select->step()) {
    StoredBoundary row;
    row.experiment_id = experiment_id;
    row.grid_point = select->column_int64(0);
    row.values = nlohmann::json::parse(select->column_text(1));
    row.status = select->column_text(2);
    row.level = select->column_int64(3);
    row.evaluations = select->column_int64(4);
    row.lattice_points = select->column_int64(5);
    row.stable_fraction = select->column_double(6);
    row.polylines = nlohmann::json::parse(select->column_text(7))
                        .get<std::vector<std::vector<std::array<double, 2>>>>();
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace bikeofc::storage
