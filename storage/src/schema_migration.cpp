#include "schema_migration.hpp"

#include <iterator>
#include <stdexcept>
#include <string>

#include "bikeofc/storage/result_store.hpp"
#include "check_lists.hpp"
#include "results_schema.hpp"
#include "table_rebuild.hpp"

namespace bikeofc::storage::detail {

std::int64_t user_version(Connection& connection) {
  auto row = connection.cached("PRAGMA user_version");
  row->step();
  return row->column_int64(0);
}

namespace {

// Foreign keys off and the legacy ALTER TABLE RENAME while the experiments table is rebuilt:
// with them, renaming the old table does not rewrite the references of points, trials'
// triggers and the views to the old name, and dropping it cascades nothing. Restored on every
// exit, also by an exception.
class RebuildPragmas {
 public:
  explicit RebuildPragmas(Connection& connection) : connection_(connection) {
    connection_.execute_script("PRAGMA foreign_keys = OFF; PRAGMA legacy_alter_table = ON;");
  }
  ~RebuildPragmas() {
    try {
      connection_.execute_script("PRAGMA legacy_alter_table = OFF; PRAGMA foreign_keys = ON;");
    } catch (...) {
      // Only fails on a broken connection, which the caller's next statement reports.
    }
  }
  RebuildPragmas(const RebuildPragmas&) = delete;
  RebuildPragmas& operator=(const RebuildPragmas&) = delete;

 private:
  Connection& connection_;
};

bool has_table(Connection& connection, const char* name) {
  auto row =
      connection.cached("SELECT COUNT(*) FROM sqlite_schema WHERE type = 'table' AND name = ?");
  row->bind(1, std::string_view(name));
  row->step();
  return row->column_int64(0) != 0;
}

bool has_column(Connection& connection, const char* table, const char* column) {
  auto row = connection.cached("SELECT COUNT(*) FROM pragma_table_info(?) WHERE name = ?");
  row->bind(1, std::string_view(table));
  row->bind(2, std::string_view(column));
  row->step();
  return row->column_int64(0) != 0;
}

// Rebuilds the experiments table in this build's layout, from that of any version since 3.
// SQLite cannot change a CHECK constraint or rename a column's meaning in place, so the table
// is rebuilt (the procedure of https://sqlite.org/lang_altertable.html#otheralter): the old
// one renamed, the objects naming its columns dropped, the new ones made by the schema file
// itself (so the DDL exists once), the rows copied, the old one dropped.
//   Version 4: experiments.status may be 'accepting', and experiments.status_message.
//   Version 7: trials_total and trials_done are results_total and results_done (trials, or
//   points analysed), and a stability experiment's trials_per_point is NULL (it was 1).
// The step to 4 rebuilds the table as it is now, so the step to 7 then has nothing to do.
void rebuild_experiments(Connection& connection) {
  if (has_column(connection, "experiments", "results_total")) return;
  const std::string status_message =
      has_column(connection, "experiments", "status_message") ? "status_message" : "''";
  connection.execute_script(
      "ALTER TABLE experiments RENAME TO experiments_old;"
      "DROP INDEX experiments_by_hash;"  // moved with the renamed table; the schema remakes it
      "DROP VIEW experiment_progress;"
      // Their bodies count trials_done; legacy_alter_table left them naming `experiments`.
      "DROP TRIGGER trials_count_delete;"
      "DROP TRIGGER stability_count_delete;");
  connection.execute_script(results_schema_sql());  // every other object exists: IF NOT EXISTS
  connection.execute_script(
      "INSERT INTO experiments (id, name, status, status_message, spec_json, spec_hash, "
      "core_version, axes_json, seed, kind, trials_per_point, results_total, results_done, "
      "created_at, updated_at) "
      "SELECT id, name, status, " +
      status_message +
      ", spec_json, spec_hash, core_version, axes_json, seed, kind, "
      "CASE kind WHEN 'stability' THEN NULL ELSE trials_per_point END, trials_total, "
      "trials_done, created_at, updated_at FROM experiments_old");
  // Every row copied with its id, so that points, trials and failed jobs still have their
  // experiment (cheaper than PRAGMA foreign_key_check over millions of trials).
  require_every_row_copied(connection,
                           "SELECT COUNT(*) FROM experiments_old o WHERE NOT EXISTS (SELECT 1 "
                           "FROM experiments e WHERE e.id = o.id)",
                           "rebuilding the experiments table", "experiments");
  connection.execute_script("DROP TABLE experiments_old");
}

// Version 5: points.point_json is gone (the experiment's spec gives every point; the copy
// was most of a large sweep's database). Also after rebuild_experiments, whose schema script
// keeps the version-3 points table as it is.
void drop_point_json(Connection& connection) {
  auto column = connection.cached(
      "SELECT COUNT(*) FROM pragma_table_info('points') WHERE name = 'point_json'");
  column->step();
  if (column->column_int64(0) == 0) return;
  // DROP COLUMN re-checks every view: the schema script of the step to 4 made version 12's
  // row sums, which name trials.balance_metric before the step to 11 adds it. Dropped here,
  // a later run of the script makes them again.
  connection.execute_script(
      "DROP VIEW IF EXISTS trial_point_sums; DROP VIEW IF EXISTS block_point_sums;"
      "ALTER TABLE points DROP COLUMN point_json");
}

// Version 6: schema_meta (made by the schema script), and point_summary clamps the Wilson
// interval to [0, 100] % as the store's own computation did (the view is now the only one)
// and reaches the trials index for one experiment's points.
void recreate_point_summary(Connection& connection) {
  connection.execute_script("DROP VIEW point_summary");
}

// Versions 8, 9 and 10: points.model may be 'bikebot' (8), experiments.kind 'threshold' (9)
// and 'boundary' (10) (and the adjacent_comparison view and the thresholds and boundaries
// tables, which the schema script run after the steps makes): lists of names that C++ spells,
// widened by the one step that widens any list (check_lists.hpp), which rebuilds the points
// and experiments tables with every row. It widens every list at once, so after the step to
// 8 the next two find nothing to do.

// Version 11: trials.balance_metric ([W]'s BM; NULL in the rows stored before, which is
// what a trial without one stores), and point_sums and point_summary aggregate it: both views
// dropped here, the schema script run after the steps makes them anew.
void add_balance_metric(Connection& connection) {
  if (!has_column(connection, "trials", "balance_metric"))
    connection.execute_script("ALTER TABLE trials ADD COLUMN balance_metric REAL");
  connection.execute_script("DROP VIEW IF EXISTS point_summary; DROP VIEW IF EXISTS point_sums;");
}

// Version 12: the trial_blocks table of "store": "summary" experiments, which the schema
// script adds; point_sums becomes the union of trial_point_sums and block_point_sums, and
// point_summary looks for blocks too: both views dropped here, made anew by the script.
void add_trial_blocks(Connection& connection) {
  connection.execute_script("DROP VIEW IF EXISTS point_summary; DROP VIEW IF EXISTS point_sums;");
}

// Version 13: the trials' provenance (worker, core version, build flags, stored_at) moves from
// every row into the provenance table, one row per distinct tuple, and the rows into
// trial_rows with their rowids (storing order) and a provenance_id; the trials table goes and
// the schema script run after the steps makes the `trials` view of the same columns. The
// views over the trials are dropped first and made anew by the script, over trial_rows.
void move_trial_provenance(Connection& connection) {
  if (!has_table(connection, "trials")) return;
  connection.execute_script(
      "DROP VIEW IF EXISTS point_summary; DROP VIEW IF EXISTS point_sums;"
      "DROP VIEW IF EXISTS trial_point_sums; DROP VIEW IF EXISTS adjacent_comparison;"
      "DROP TRIGGER IF EXISTS trials_count_delete;"
      "ALTER TABLE trials RENAME TO trials_old;");
  connection.execute_script(results_schema_sql());  // provenance, trial_rows, the views
  connection.execute_script(
      "INSERT INTO provenance (worker, core_version, build_flags, stored_at) "
      "SELECT DISTINCT worker, core_version, build_flags, stored_at FROM trials_old;"
      "CREATE TEMP TABLE provenance_of (worker, core_version, build_flags, stored_at, id,"
      "  PRIMARY KEY (worker, core_version, build_flags, stored_at)) WITHOUT ROWID;"
      "INSERT INTO temp.provenance_of SELECT worker, core_version, build_flags, stored_at, id "
      "FROM provenance;"
      "INSERT INTO trial_rows (rowid, experiment_id, point, trial, seed, skid, fell, skid_time, "
      "rms_cog_lean, max_curvature, max_steer_rate, rms_steer, rms_upper_lean, balance_metric, "
      "intervals, run_seconds, provenance_id) "
      "SELECT t.rowid, t.experiment_id, t.point, t.trial, t.seed, t.skid, t.fell, t.skid_time, "
      "t.rms_cog_lean, t.max_curvature, t.max_steer_rate, t.rms_steer, t.rms_upper_lean, "
      "t.balance_metric, t.intervals, t.run_seconds, o.id FROM trials_old t "
      "JOIN temp.provenance_of o ON o.worker = t.worker AND o.core_version = t.core_version "
      "AND o.build_flags = t.build_flags AND o.stored_at = t.stored_at ORDER BY t.rowid;"
      "DROP TABLE temp.provenance_of;");
  require_every_row_copied(
      connection, "SELECT (SELECT COUNT(*) FROM trials_old) - (SELECT COUNT(*) FROM trial_rows)",
      "moving the trials to trial_rows", "trials");
  connection.execute_script("DROP TABLE trials_old");
}

using MigrationStep = void (*)(Connection&);
// kMigrationSteps[v - kOldestMigratedSchemaVersion] takes a file from version v to v + 1.
constexpr MigrationStep kMigrationSteps[] = {
    rebuild_experiments, drop_point_json,      recreate_point_summary, rebuild_experiments,
    widen_check_lists,   widen_check_lists,    widen_check_lists,      add_balance_metric,
    add_trial_blocks,    move_trial_provenance};
static_assert(kOldestMigratedSchemaVersion +
                      static_cast<std::int64_t>(std::size(kMigrationSteps)) ==
                  kResultSchemaVersion,
              "one migration step per schema version since the oldest migrated one");

}  // namespace

SchemaVersions read_schema_versions(Connection& connection) {
  SchemaVersions found;
  found.version = user_version(connection);
  found.compatible_version = found.version;
  if (has_table(connection, "schema_meta")) {
    auto row = connection.cached("SELECT value FROM schema_meta WHERE key = 'compatible_version'");
    if (row->step()) found.compatible_version = row->column_int64(0);
  }
  return found;
}

std::optional<std::string> unreadable_reason(const std::string& path, const SchemaVersions& found) {
  const std::string current = std::to_string(kResultSchemaVersion);
  if (found.version == 0) return "'" + path + "' is not a bikeofc result database";
  if (found.version < kOldestMigratedSchemaVersion) {
    return "result database '" + path + "' has schema version " + std::to_string(found.version) +
           ", older than any this build reads (" + std::to_string(kOldestMigratedSchemaVersion) +
           " to " + current + "): open it with the bikeofc that wrote it";
  }
  if (found.version > kResultSchemaVersion && found.compatible_version > kResultSchemaVersion) {
    return "result database '" + path + "' has schema version " + std::to_string(found.version) +
           ", written by a newer bikeofc and readable only by builds of schema version " +
           std::to_string(found.compatible_version) + " or later; this build has schema version " +
           current + " (it reads versions " + std::to_string(kOldestMigratedSchemaVersion) +
           " to " + current + " and newer ones compatible with it): use a newer bikeofc";
  }
  return std::nullopt;
}

namespace {

// Whether a file of `version` needs what migrate_to_current does: an older one its steps, a
// current one whose lists lack a name of this build's their widening. A newer file's schema
// is its writer's: left alone.
bool needs_migration(Connection& connection, std::int64_t version) {
  if (version < kOldestMigratedSchemaVersion || version > kResultSchemaVersion) return false;
  return version < kResultSchemaVersion || !widened_check_lists(connection).empty();
}

}  // namespace

void migrate_to_current(Connection& connection) {
  if (!needs_migration(connection, user_version(connection))) return;
  RebuildPragmas pragmas(connection);
  Transaction transaction(connection);
  const std::int64_t version = user_version(connection);  // another process may have migrated it
  if (!needs_migration(connection, version)) return;
  for (std::int64_t step = version; step < kResultSchemaVersion; ++step) {
    kMigrationSteps[step - kOldestMigratedSchemaVersion](connection);
  }
  // A list that this build has widened since the file's version (a kind, a model added).
  widen_check_lists(connection);
  // What is new; stamps user_version and compatible_version.
  connection.execute_script(results_schema_sql());
  const std::int64_t reached = user_version(connection);
  if (reached != kResultSchemaVersion) {
    throw std::logic_error("result database '" + connection.path() +
                           "': migration ended at version " + std::to_string(reached));
  }
  transaction.commit();
}

}  // namespace bikeofc::storage::detail
