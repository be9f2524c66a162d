#pragma once
// The SQL columns of a stored record, from its field list (core/record_fields.hpp): one
// column per field, named as the field, bound and read in the list's order. Flags and counts
// are INTEGER (flags 0/1, a 64-bit unsigned value as its two's complement, read back exactly,
// an absent optional count NULL); numbers REAL, NaN and an absent optional stored as NULL;
// text TEXT; an enum TEXT, its name (its bind_value and read_value are where its names are);
// any other value (a JSON document, a threshold's polylines) TEXT, its JSON as nlohmann dumps
// it (17 significant digits, so that numbers read back bit for bit).

#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "bikeofc/core/record_fields.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// A field stored as its JSON text: a value of no column type of its own (never a number: one
/// of a type without bind_value and read_value below does not compile).
template <class Value>
inline constexpr bool is_json_column =
    !std::is_arithmetic_v<Value> && !std::is_same_v<Value, std::optional<double>> &&
    !std::is_same_v<Value, std::optional<std::int64_t>> && !std::is_same_v<Value, std::string> &&
    !std::is_enum_v<Value>;

/// The declared type of a field's column in schemas/results.sql.
template <class Value>
constexpr std::string_view sql_type() {
  if constexpr (std::is_same_v<Value, double> || std::is_same_v<Value, std::optional<double>>) {
    return "REAL";
  } else if constexpr (std::is_same_v<Value, std::string> || std::is_enum_v<Value> ||
                       is_json_column<Value>) {
    return "TEXT";
  } else {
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

/// "name1, name2, ...": the record's columns alone; each name after `table` when given.
template <class Record>
std::string column_list(std::string_view table = "") {
  return column_names<Record>(table).substr(2);
}

/// "name = excluded.name, ..." for each field not named in `key` (an upsert's SET clause).
template <class Record>
std::string excluded_assignments(std::initializer_list<std::string_view> key) {
  std::string assignments;
  core::for_each_field<Record>([&](const auto& field) {
    for (std::string_view name : key) {
      if (name == field.name) return;
    }
    if (!assignments.empty()) assignments += ", ";
    assignments += std::string(field.name) + " = excluded." + std::string(field.name);
  });
  return assignments;
}

inline void bind_value(Statement& statement, int index, bool value) {
  statement.bind(index, std::int64_t{value ? 1 : 0});
}
inline void bind_value(Statement& statement, int index, std::int32_t value) {
  statement.bind(index, std::int64_t{value});
}
inline void bind_value(Statement& statement, int index, std::int64_t value) {
  statement.bind(index, value);
}
inline void bind_value(Statement& statement, int index, std::uint64_t value) {
  statement.bind(index, static_cast<std::int64_t>(value));  // two's complement
}
inline void bind_value(Statement& statement, int index, const std::optional<std::int64_t>& value) {
  if (value) {
    statement.bind(index, *value);
  } else {
    statement.bind_null(index);
  }
}
inline void bind_value(Statement& statement, int index, double value) {
  statement.bind(index, value);
}
inline void bind_value(Statement& statement, int index, const std::string& value) {
  statement.bind(index, std::string_view(value));
}
template <class Value>
requires is_json_column<Value>
void bind_value(Statement& statement, int index, const Value& value) {
  if constexpr (std::is_same_v<Value, nlohmann::json>) {
    statement.bind(index, std::string_view(value.dump()));
  } else {
    statement.bind(index, std::string_view(nlohmann::json(value).dump()));
  }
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
inline void read_value(const Statement& statement, int column, std::int64_t& value) {
  value = statement.column_int64(column);
}
inline void read_value(const Statement& statement, int column, std::uint64_t& value) {
  value = static_cast<std::uint64_t>(statement.column_int64(column));
}
inline void read_value(const Statement& statement, int column, std::optional<std::int64_t>& value) {
  value = statement.is_null(column) ? std::nullopt
                                    : std::optional<std::int64_t>(statement.column_int64(column));
}
inline void read_value(const Statement& statement, int column, double& value) {
  value = statement.column_double(column);
}
inline void read_value(const Statement& statement, int column, std::string& value) {
  value = statement.column_text(column);
}
template <class Value>
requires is_json_column<Value>
void read_value(const Statement& statement, int column, Value& value) {
  value = nlohmann::json::parse(statement.column_text(column)).template get<Value>();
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

/// Inserts each record as one row with `insert`, whose parameters are the record's fields.
template <class Record>
void insert_rows(Statement& insert, std::span<const Record> records) {
  for (const Record& record : records) {
    insert.reset();
    int index = 1;
    bind_fields(insert, index, record);
    insert.step();
  }
}

/// The records of every row `select` gives, in its order; its columns are the record's fields.
template <class Record>
std::vector<Record> read_rows(Statement& select) {
  std::vector<Record> records;
  while (select.step()) {
    Record record;
    int column = 0;
    read_fields(select, column, record);
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace bikeofc::storage::detail
