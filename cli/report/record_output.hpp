#pragma once
// JSON values, CSV cells and table cells of result records, driven by their field lists
// (core/record_fields.hpp): one key or column per field, named as the field. Flags are
// spelled one way in every output: JSON true/false, and the same words in CSV cells and
// tables (bool_text; pandas and R read them as booleans; the database stores 0/1); absent
// values and NaN are JSON null and an empty CSV cell ("-" in a table).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bikeofc/core/record_fields.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {

/// A flag as every text output of bikeofc spells it: "true" or "false".
inline const char* bool_text(bool value) { return value ? "true" : "false"; }

inline nlohmann::ordered_json json_value(bool value) { return value; }
inline nlohmann::ordered_json json_value(std::int32_t value) { return value; }
inline nlohmann::ordered_json json_value(double value) { return json_number(value); }
inline nlohmann::ordered_json json_value(const std::optional<double>& value) {
  return value ? json_number(*value) : nlohmann::ordered_json(nullptr);
}

inline std::string csv_cell(bool value) { return bool_text(value); }
inline std::string csv_cell(std::int32_t value) { return std::to_string(value); }
inline std::string csv_cell(double value) { return exact_number(value); }
inline std::string csv_cell(const std::optional<double>& value) {
  return value ? exact_number(*value) : "";
}

inline std::string table_cell(bool value) { return bool_text(value); }
inline std::string table_cell(std::int32_t value) { return std::to_string(value); }
inline std::string table_cell(double value) { return format_number(value, "%.5g"); }
inline std::string table_cell(const std::optional<double>& value) {
  return value ? table_cell(*value) : "-";
}

/// Sets line[name] for each field of `record`; null for each field when it is absent.
template <class Record>
void add_json_fields(nlohmann::ordered_json& line, const std::optional<Record>& record) {
  core::for_each_field<Record>([&](const auto& field) {
    line[std::string(field.name)] =
        record ? json_value((*record).*field.member) : nlohmann::ordered_json(nullptr);
  });
}

template <class Record>
void add_columns(std::vector<TableColumn>& columns) {
  core::for_each_field<Record>(
      [&](const auto& field) { columns.push_back({std::string(field.name)}); });
}

/// Appends one cell per field (CSV cells when csv, else table cells); empty (CSV) or "-"
/// cells when `record` is absent.
template <class Record>
void add_cells(std::vector<std::string>& cells, const std::optional<Record>& record, bool csv) {
  core::for_each_field<Record>([&](const auto& field) {
    if (!record) {
      cells.push_back(csv ? "" : "-");
    } else {
      const auto& value = (*record).*field.member;
      cells.push_back(csv ? csv_cell(value) : table_cell(value));
    }
  });
}

}  // namespace bikeofc::cli
