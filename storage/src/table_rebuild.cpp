// A table rebuilt in another layout (table_rebuild.hpp).

#include "table_rebuild.hpp"

#include <stdexcept>
#include <utility>

namespace bikeofc::storage::detail {
namespace {

// `name` quoted as an SQL identifier (our schema's names, quoted all the same).
std::string quoted(const std::string& name) {
  std::string text = "\"";
  text += name;
  text += '"';
  return text;
}

bool exists(Connection& connection, const std::string& name) {
  auto row = connection.cached("SELECT COUNT(*) FROM sqlite_schema WHERE name = ?");
  row->bind(1, std::string_view(name));
  row->step();
  return row->column_int64(0) != 0;
}

// (name, declared type) of each column of `table`, in table order.
std::vector<std::pair<std::string, std::string>> columns_of(Connection& connection,
                                                            const std::string& table) {
  std::vector<std::pair<std::string, std::string>> columns;
  auto names = connection.cached("SELECT name, type FROM pragma_table_info(?) ORDER BY cid");
  names->bind(1, std::string_view(table));
  while (names->step()) columns.emplace_back(names->column_text(0), names->column_text(1));
  return columns;
}

// The indexes and triggers of `table`, which move with it when it is renamed; not the
// automatic indexes of its keys (no statement).
struct Dependent {
  std::string type;  // "index" or "trigger"
  std::string name;
  std::string sql;  // its CREATE statement, naming `table`
};
std::vector<Dependent> dependents_of(Connection& connection, const std::string& table) {
  std::vector<Dependent> dependents;
  auto select = connection.cached(
      "SELECT type, name, sql FROM sqlite_schema WHERE type IN ('index', 'trigger') AND "
      "tbl_name = ? AND sql IS NOT NULL");
  select->bind(1, std::string_view(table));
  while (select->step()) {
    dependents.push_back({select->column_text(0), select->column_text(1), select->column_text(2)});
  }
  return dependents;
}

}  // namespace

void require_every_row_copied(Connection& connection, const std::string& missing_sql,
                              const std::string& rebuilding, const std::string& rows) {
  auto missing = connection.cached(missing_sql);
  missing->step();
  if (missing->column_int64(0) != 0) {
    throw std::runtime_error("result database '" + connection.path() + "': " + rebuilding +
                             " lost " + std::to_string(missing->column_int64(0)) + " " + rows +
                             "; the file is unchanged");
  }
}

void rebuild_tables(Connection& connection, const std::vector<std::string>& tables,
                    const std::string& schema_sql) {
  if (tables.empty()) return;
  std::vector<Dependent> dependents;
  for (const std::string& table : tables) {
    const std::vector<Dependent> own = dependents_of(connection, table);
    connection.execute_script("ALTER TABLE " + quoted(table) + " RENAME TO " +
                              quoted(table + "_old"));
    // Moved with the renamed table, and in the way of the new one's (names are the schema's).
    for (const Dependent& dependent : own) {
      connection.execute_script(
          std::string(dependent.type == "index" ? "DROP INDEX " : "DROP TRIGGER ") +
          quoted(dependent.name));
    }
    dependents.insert(dependents.end(), own.begin(), own.end());
  }
  connection.execute_script(schema_sql);  // the new tables; every other object exists
  for (const std::string& table : tables) {
    const std::string old_table = table + "_old";
    const auto new_columns = columns_of(connection, table);
    std::string columns;
    for (const auto& [name, type] : columns_of(connection, old_table)) {
      bool present = false;
      for (const auto& column : new_columns) present = present || column.first == name;
      if (!present) {
        connection.execute_script("ALTER TABLE " + quoted(table) + " ADD COLUMN " + quoted(name) +
                                  " " + type);
      }
      if (!columns.empty()) columns += ", ";
      columns += quoted(name);
    }
    connection.execute_script("INSERT INTO " + quoted(table) + " (" + columns + ") SELECT " +
                              columns + " FROM " + quoted(old_table));
    require_every_row_copied(connection,
                             "SELECT (SELECT COUNT(*) FROM " + quoted(old_table) +
                                 ") - (SELECT COUNT(*) FROM " + quoted(table) + ")",
                             "rebuilding the " + table + " table", table);
    connection.execute_script("DROP TABLE " + quoted(old_table));
  }
  for (const Dependent& dependent : dependents) {
    if (!exists(connection, dependent.name)) connection.execute_script(dependent.sql);
  }
}

}  // namespace bikeofc::storage::detail
