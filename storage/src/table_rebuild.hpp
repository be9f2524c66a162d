#pragma once
// A table rebuilt in another layout, by SQLite's procedure for what ALTER TABLE cannot change
// (https://sqlite.org/lang_altertable.html#otheralter): a CHECK constraint's list. The caller
// holds the transaction, with foreign keys off and the legacy rename (schema_migration.cpp's
// RebuildPragmas), so that renaming a table rewrites no reference to it in other tables,
// triggers and views, and dropping the old one cascades nothing.

#include <string>
#include <vector>

#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// Throws, naming what a rebuild lost, unless `missing_sql` counts no row of the old table
/// missing from the new one. The migration's transaction then leaves the file as it was.
void require_every_row_copied(Connection& connection, const std::string& missing_sql,
                              const std::string& rebuilding, const std::string& rows);

/// Rebuilds each of `tables` as `schema_sql` (the schema script, whose CREATE ... IF NOT
/// EXISTS makes what is missing) makes it: the old table renamed, its indexes and triggers
/// (which move with it) dropped, the script run, every column of the old table copied into
/// the new one (a column the new layout lacks, such as a parameter a newer build added to the
/// points table, added to it first, so that nothing is lost), the count of rows checked, the
/// old table dropped, and its indexes and triggers that the script did not make again made as
/// they were (a user's own index too). Rows keep their keys (the experiments' ids, the
/// WITHOUT ROWID tables' primary keys), so that what refers to them still does.
void rebuild_tables(Connection& connection, const std::vector<std::string>& tables,
                    const std::string& schema_sql);

}  // namespace bikeofc::storage::detail
