#pragma once
// Upgrades a result database of an older schema version in place (schemas/results.sql).

#include <cstdint>

#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// The oldest schema version that migrate_to_current() upgrades.
inline constexpr std::int64_t kOldestMigratedSchemaVersion = 3;

/// Migrates the database to kResultSchemaVersion if it is of version
/// kOldestMigratedSchemaVersion or later (a no-op at the current version), in one
/// immediate transaction: another process opening the file at once waits and then finds it
/// migrated. Must be called outside a transaction (it switches foreign keys off meanwhile,
/// which SQLite only allows there). @throws std::runtime_error, StorageUnavailable; the file
/// is then unchanged.
void migrate_to_current(Connection& connection);

}  // namespace bikeofc::storage::detail
