#pragma once
// The lists of names in the schema's CHECK constraints (column IN ('a', 'b', ...)), spelled
// in C++ where the names are (the kinds, core's models, the statuses) and written into
// schemas/results.sql in place of its markers @table.column@ (results_schema.hpp), so that a
// list exists once. A file made by a build with fewer names (an older one) has narrower lists:
// widen_check_lists rebuilds its tables, with no migration step of its own.

#include <optional>
#include <string>
#include <vector>

#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

struct CheckList {
  std::string table;
  std::string column;
  std::vector<std::string> names;
  /// "@table.column@": where the list goes in schemas/results.sql.
  std::string marker() const { return "@" + table + "." + column + "@"; }
};

/// This build's lists: experiments.status (the stored statuses), experiments.kind
/// (spec::kind_names), points.model (core's models), then each kind's of its own tables
/// (StorageKind::check_lists: thresholds.edge and .status, boundaries.status).
const std::vector<CheckList>& check_lists();

/// The names of `list`'s column in the CHECK of its table as the file stores it
/// (sqlite_schema.sql); nullopt when the file has no such table or no such list.
std::optional<std::vector<std::string>> stored_check_list(Connection& connection,
                                                          const CheckList& list);

/// The lists of a table that lacks a name of this build's, each widened to this build's names
/// followed by the file's others (a newer build's, which are never dropped), and the others as
/// they are; empty when every stored list has every name of this build's.
std::vector<CheckList> widened_check_lists(Connection& connection);

/// The migration step that replaces a version's widening of a list: rebuilds each table whose
/// stored list lacks a name (widened_check_lists) by SQLite's procedure (table_rebuild.hpp),
/// every row kept; a no-op when none does. In the caller's transaction, with foreign keys off
/// and the legacy rename (migrate_to_current's RebuildPragmas). @throws std::runtime_error
/// (a row not copied), StorageUnavailable.
void widen_check_lists(Connection& connection);

}  // namespace bikeofc::storage::detail
