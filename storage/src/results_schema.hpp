#pragma once
// The result database's DDL: schemas/results.sql with the points table's parameter columns
// filled in from core's parameter registry, so that a parameter's column is spelled once.

#include <string>
#include <string_view>

#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// "speed REAL,\n  damping TEXT,\n  ...": the points table's parameter columns, one per
/// sweepable registry entry in registry order, each followed by a comma.
std::string point_parameter_columns_ddl();

/// schemas/results.sql with point_parameter_columns_ddl() in place of its marker line.
const std::string& results_schema_sql();

/// Adds to the points table each parameter column it lacks (a database made before the
/// parameter was added; its rows get NULL there). A no-op on a current database.
void add_missing_point_parameter_columns(Connection& connection);

}  // namespace bikeofc::storage::detail
