// The result database's DDL with the registry's point columns (results_schema.hpp).

#include "results_schema.hpp"

#include <regex>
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

std::string quoted_names(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) {
    if (!list.empty()) list += ", ";
    list += "'" + name + "'";  // names C++ spells, never user text
  }
  return list;
}

std::string results_schema_sql(const std::vector<CheckList>& lists) {
  std::string text(kResultsSchemaSql);
  const std::size_t marker = text.find(kMarker);
  if (marker == std::string::npos)
    throw std::logic_error("schemas/results.sql has no " + std::string(kMarker));
  const std::size_t line_start = text.rfind('\n', marker) + 1;
  text.insert(line_start, point_parameter_columns_ddl());
  for (const CheckList& list : lists) {
    const std::string list_marker = list.marker();
    const std::size_t at = text.find(list_marker);
    if (at == std::string::npos || text.find(list_marker, at + 1) != std::string::npos)
      throw std::logic_error("schemas/results.sql has not one " + list_marker);
    text.replace(at, list_marker.size(), quoted_names(list.names));
  }
  // A marker of a list that C++ does not give.
  std::smatch unknown;
  if (std::regex_search(text, unknown, std::regex("@\\w+\\.\\w+@")))
    throw std::logic_error("schemas/results.sql has " + unknown.str() + ", which no list fills");
  return text;
}

const std::string& results_schema_sql() {
  static const std::string sql = results_schema_sql(check_lists());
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
