#pragma once
// The result database's schema identity and its upgrade (schemas/results.sql). As Chromium's
// sql::MetaTable: PRAGMA user_version is the version of the file's schema, and
// schema_meta.compatible_version the oldest version whose builds can still read and write
// it. A build of schema version V
//   - migrates a file of version kOldestMigratedSchemaVersion..V-1 forward (read-write), or
//     reads it as it is (read-only);
//   - opens a newer file whose compatible_version is <= V as it is (never migrating back);
//   - refuses an older or an incompatible newer file, saying which bikeofc reads it.

#include <cstdint>
#include <optional>
#include <string>

#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// The oldest schema version that migrate_to_current() upgrades.
inline constexpr std::int64_t kOldestMigratedSchemaVersion = 3;

struct SchemaVersions {
  std::int64_t version = 0;             // PRAGMA user_version; 0 for a file without one
  std::int64_t compatible_version = 0;  // = version for files older than schema_meta (6)
};

/// The file's PRAGMA user_version: the schema version its tables are at.
std::int64_t user_version(Connection& connection);

SchemaVersions read_schema_versions(Connection& connection);

/// Why this build cannot open a file of `found` (nullopt: it can, read-only as it is if
/// older). Names the file and the versions; `found.version` 0 means not a bikeofc database.
std::optional<std::string> unreadable_reason(const std::string& path, const SchemaVersions& found);

/// Migrates the database to kResultSchemaVersion if it is of version
/// kOldestMigratedSchemaVersion or later and older, or of this version with a narrower list
/// (a no-op otherwise), in one immediate
/// transaction: another process opening the file at once waits and then finds it migrated.
/// Each version's step does what the schema file's CREATE ... IF NOT EXISTS cannot (rebuild
/// a table, drop a column, drop a view that changed); the schema file then adds what is new
/// and stamps both versions. A file of this version whose CHECK lists lack a name of this
/// build's (a kind or model added since it was made) has its tables rebuilt with them
/// (widen_check_lists, check_lists.hpp) in the same transaction; a list is never narrowed. Must be
/// called outside a transaction (it switches foreign keys off meanwhile, which SQLite only allows
/// there). @throws std::runtime_error, StorageUnavailable; the file is then unchanged.
void migrate_to_current(Connection& connection);

}  // namespace bikeofc::storage::detail
