#pragma once
// The result database's DDL: schemas/results.sql with the points table's parameter columns
// filled in from core's parameter registry, so that a parameter's column is spelled once, and
// its CHECK lists from C++'s names (check_lists.hpp).

#include <string>
#include <string_view>
#include <vector>

#include "check_lists.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// "speed REAL,\n  damping TEXT,\n  ...": the points table's parameter columns, one per
/// sweepable registry entry in registry order, each followed by a comma.
std::string point_parameter_columns_ddl();

/// `names` as an SQL list: "'a', 'b', 'c'".
std::string quoted_names(const std::vector<std::string>& names);

/// schemas/results.sql with point_parameter_columns_ddl() in place of its marker line and each
/// of `lists` in place of its marker (CheckList::marker). @throws std::logic_error when the
/// file lacks a list's marker or has one that no list fills.
std::string results_schema_sql(const std::vector<CheckList>& lists);
/// The same with this build's lists (check_lists()), made once.
const std::string& results_schema_sql();

/// Adds to the points table each parameter column it lacks (a database made before the
/// parameter was added; its rows get NULL there). A no-op on a current database.
void add_missing_point_parameter_columns(Connection& connection);

}  // namespace bikeofc::storage::detail
