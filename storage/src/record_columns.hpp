#pragma once
// The SQL columns of a result record, from its field list (core/record_fields.hpp): one
// column per field, named as the field, bound and read in the list's order. Flags and counts
// are INTEGER (flags 0/1); numbers REAL, NaN and an absent optional stored as NULL.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "bikeofc/core/record_fields.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// The declared type of a field's column in schemas/results.sql.
template <class Value>
constexpr std::string_view sql_type() {
  if constexpr (std::is_same_v<Value, double> || std::is_same_v<Value, std::optional<double>>) {
    return "REAL";
  } else {
    static_assert(std::is_same_v<Value, bool> || std::is_same_v<Value, std::int32_t>,
                  "a field type without a column type");
    return "INTEGER";
  }
}

/// ", name1, name2, ..." for a column list after other columns; each name after `table`
/// (e.g. "s.") when given.
template <class Record>
std::string column_names(std::string_view table = "") {
  std::string names;
  core::for_each_field<Record>([&](const auto& field) {
    names += ", ";
    names += table;
    names += field.name;  // identifiers of the fixed field list, never user text
  });
  return names;
}

inline void bind_value(Statement& statement, int index, bool value) {
  statement.bind(index, std::int64_t{value ? 1 : 0});
}
inline void bind_value(Statement& statement, int index, std::int32_t value) {
  statement.bind(index, std::int64_t{value});
}
inline void bind_value(Statement& statement, int index, double value) {
  statement.bind(index, value);
}
inline void bind_value(Statement& statement, int index, const std::optional<double>& value) {
  if (value) {
    statement.bind(index, *value);
  } else {
    statement.bind_null(index);
  }
}

/// Binds the record's fields to parameters index, index + 1, ...; advances index past them.
template <class Record>
void bind_fields(Statement& statement, int& index, const Record& record) {
  core::for_each_field<Record>(
      [&](const auto& field) { bind_value(statement, index++, record.*field.member); });
}

/// Binds NULL to the parameters of an absent record's fields.
template <class Record>
void bind_absent_fields(Statement& statement, int& index) {
  core::for_each_field<Record>([&](const auto&) { statement.bind_null(index++); });
}

inline void read_value(const Statement& statement, int column, bool& value) {
  value = statement.column_int64(column) != 0;
}
inline void read_value(const Statement& statement, int column, std::int32_t& value) {
  value = static_cast<std::int32_t>(statement.column_int64(column));
}
inline void read_value(const Statement& statement, int column, double& value) {
  value = statement.column_double(column);
}
inline void read_value(const Statement& statement, int column, std::optional<double>& value) {
  value = statement.is_null(column) ? std::nullopt
                                    : std::optional<double>(statement.column_double(column));
}

/// Reads the record's fields from result columns column, column + 1, ...; advances column.
template <class Record>
void read_fields(const Statement& statement, int& column, Record& record) {
  core::for_each_field<Record>(
      [&](const auto& field) { read_value(statement, column++, record.*field.member); });
}

/// Reads an optional record: absent when all its columns are NULL. Advances column.
template <class Record>
std::optional<Record> read_optional_fields(const Statement& statement, int& column) {
  bool any = false;
  for (std::size_t i = 0; i < core::field_count<Record>; ++i)
    any = any || !statement.is_null(column + static_cast<int>(i));
  if (!any) {
    column += static_cast<int>(core::field_count<Record>);
    return std::nullopt;
  }
  Record record;
  read_fields(statement, column, record);
  return record;
}

}  // namespace bikeofc::storage::detail
