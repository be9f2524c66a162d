#pragma once
// One field list per result record (TrialResult, DiscreteStability, ContinuousStability):
// each field once, with its name, member, unit and meaning. The wire conversion (protocol/),
// the SQL columns (storage/) and the CLI's JSON and CSV (cli/) are driven by these lists, so
// that a new result is one entry plus its member (and its IDL member and schema column, which
// DDS and SQLite need spelled out; tests check that they match the list).

#include <cstddef>
#include <string_view>
#include <tuple>

namespace bikeofc::core {

template <class Record, class Value>
struct RecordField {
  std::string_view name;  // SQL column, JSON key and CSV header
  Value Record::*member;  // the IDL member of the record's wire struct has the member's name
  std::string_view unit;  // "" for flags, counts and ratios
  std::string_view help;
};
// Spelled out because clang 14 (the fuzz build's compiler) does not deduce an aggregate's
// template arguments from its initialiser (C++20's P1816).
template <class Record, class Value>
RecordField(std::string_view, Value Record::*, std::string_view, std::string_view)
    -> RecordField<Record, Value>;

/// Specialised by each record: `static constexpr std::tuple fields{RecordField{...}, ...};`.
template <class Record>
struct RecordFields;

/// Calls visit(field) for each field of Record, in the list's order.
template <class Record, class Visitor>
constexpr void for_each_field(Visitor&& visit) {
  std::apply([&](const auto&... field) { (visit(field), ...); }, RecordFields<Record>::fields);
}

template <class Record>
inline constexpr std::size_t field_count =
    std::tuple_size_v<decltype(RecordFields<Record>::fields)>;

namespace detail {
struct AnyMember {
  template <class Value>
  operator Value() const;  // only named in unevaluated braced initialisation
};
}  // namespace detail

/// The number of members of an aggregate (its brace-initialisable members): for checking at
/// compile time that a record's field list, or its IDL struct, has every member.
template <class Aggregate, class... Members>
constexpr std::size_t member_count() {
  if constexpr (requires { Aggregate{Members{}..., detail::AnyMember{}}; }) {
    return member_count<Aggregate, Members..., detail::AnyMember>();
  } else {
    return sizeof...(Members);
  }
}

}  // namespace bikeofc::core

/// One entry of a field list: BIKEOFC_RECORD_FIELD(member, name, unit, help). Inside a
/// RecordFields<R> specialisation, which says `using Record = R;`.
#define BIKEOFC_RECORD_FIELD(member, name, unit, help) \
  ::bikeofc::core::RecordField{name, &Record::member, unit, help},
