// A result database's pragmas and schema on a new connection (result_file.hpp).

#include "result_file.hpp"

#include <stdexcept>

#include "bikeofc/storage/result_store.hpp"
#include "results_schema.hpp"
#include "schema_migration.hpp"
#include "sql_math_functions.hpp"

namespace bikeofc::storage::detail {
namespace {

// The version the file is read as. @throws std::runtime_error if this build cannot open it.
std::int64_t check_version(Connection& connection, const SchemaVersions& found) {
  if (auto reason = unreadable_reason(connection.path(), found)) throw std::runtime_error(*reason);
  return found.version;
}

}  // namespace

std::int64_t prepare_result_file(Connection& connection, const std::string& path, bool read_only) {
  // No busy_timeout: it would replace the connection's own bounded wait for another
  // process's lock (sqlite_connection.cpp, database_waits.hpp).
  connection.execute_script("PRAGMA foreign_keys = ON;");
  ensure_math_functions(connection);
  if (read_only) {
    // An older file is read as it is: migrating it would write.
    return check_version(connection, read_schema_versions(connection));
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
  migrate_to_current(connection);  // a no-op for a new file or a current one
  // Two processes may open a new file at once: the immediate transaction serialises them
  // and the second sees the first one's schema.
  std::int64_t schema_version = kResultSchemaVersion;
  Transaction transaction(connection);
  const SchemaVersions found = read_schema_versions(connection);
  if (found.version == 0) {
    auto tables = connection.cached("SELECT COUNT(*) FROM sqlite_schema");
    tables->step();
    if (tables->column_int64(0) != 0) {
      throw std::runtime_error("'" + path +
                               "' is an SQLite database but not a bikeofc one "
                               "(it has tables but no schema version)");
    }
    connection.execute_script(results_schema_sql());
    if (user_version(connection) != kResultSchemaVersion) {
      throw std::logic_error("schemas/results.sql stamps user_version " +
                             std::to_string(user_version(connection)) +
                             ", not kResultSchemaVersion " + std::to_string(kResultSchemaVersion));
    }
  } else {
    schema_version = check_version(connection, found);
    if (schema_version < kResultSchemaVersion) {
      throw std::logic_error("result database '" + path + "' of schema version " +
                             std::to_string(schema_version) + " was not migrated");
    }
    // A parameter added to the registry since the file was made gets its column (NULL
    // in the rows already stored). A newer file's schema is its writer's: left alone.
    if (schema_version == kResultSchemaVersion) add_missing_point_parameter_columns(connection);
  }
  transaction.commit();
  return schema_version;
}

}  // namespace bikeofc::storage::detail
