// The result database's DDL with the registry's point columns (results_schema.hpp).

#include "results_schema.hpp"

#include <set>
#include <stdexcept>

#include "bikeofc/core/parameter_registry.hpp"

namespace bikeofc::storage::detail {
extern const std::string_view kResultsSchemaSql;  // schemas/results.sql, embedded by CMake

namespace {

constexpr std::string_view kMarker = "@point_parameter_columns@";

const char* column_type(core::ParameterType type) {
  switch (type) {
    case core::ParameterType::number:
      return "REAL";
    case core::ParameterType::integer:
      return "INTEGER";
    case core::ParameterType::choice:
      return "TEXT";
  }
  return nullptr;
}

}  // namespace

std::string point_parameter_columns_ddl() {
  std::string columns;
  for (const core::Parameter& parameter : core::parameters()) {
    if (!parameter.sweepable) continue;
    // Identifiers from the registry, never user text.
    columns += "  " + std::string(parameter.name) + " " + column_type(parameter.type) + ",\n";
  }
  return columns;
}

const std::string& results_schema_sql() {
  static const std::string sql = [] {
    std::string text(kResultsSchemaSql);
    const std::size_t marker = text.find(kMarker);
    if (marker == std::string::npos)
      throw std::logic_error("schemas/results.sql has no " + std::string(kMarker));
    const std::size_t line_start = text.rfind('\n', marker) + 1;
    text.insert(line_start, point_parameter_columns_ddl());
    return text;
  }();
  return sql;
}

void add_missing_point_parameter_columns(Connection& connection) {
  std::set<std::string> present;
  auto columns = connection.cached("SELECT name FROM pragma_table_info('points')");
  while (columns->step()) present.insert(columns->column_text(0));
  for (const core::Parameter& parameter : core::parameters()) {
    if (!parameter.sweepable || present.contains(std::string(parameter.name))) continue;
    connection.execute_script("ALTER TABLE points ADD COLUMN " + std::string(parameter.name) + " " +
                              column_type(parameter.type));
  }
}

}  // namespace bikeofc::storage::detail
