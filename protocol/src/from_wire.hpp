#pragma once
// What reading a sample off the wire gives: the value, or why the sample was refused. Every
// conversion from a wire type that validates returns a FromWire; a reader hands the refusal's
// reason out as Received::malformed (the coordinator logs "dropped a malformed X: <why>"),
// the message fuzzer's path as Decoded::why (wire_decoding.hpp).

#include <concepts>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "bikeofc/protocol/messages.hpp"

namespace bikeofc::protocol::wire {

/// Why a sample was refused: a field, its value and what is allowed, or what is wrong.
struct Refusal {
  std::string why;
};

/// The value read off the wire, or the Refusal of the sample (as std::expected in C++23).
/// Anything a Value is made from converts, so `return trials;` and `return Refusal{...};`
/// both end a conversion.
template <class Value>
class FromWire {
 public:
  template <class From>
  requires std::constructible_from<Value, From&&> &&
      (!std::same_as<std::remove_cvref_t<From>, Refusal>)FromWire(From&& value)
      : outcome_(std::in_place_index<0>, std::forward<From>(value)) {}
  FromWire(Refusal refusal) : outcome_(std::in_place_index<1>, std::move(refusal)) {}

  bool accepted() const { return outcome_.index() == 0; }
  explicit operator bool() const { return accepted(); }
  /// The value; only when accepted().
  Value& operator*() { return std::get<0>(outcome_); }
  const Value& operator*() const { return std::get<0>(outcome_); }
  /// The refusal; only when !accepted().
  const Refusal& refusal() const { return std::get<1>(outcome_); }

 private:
  std::variant<Value, Refusal> outcome_;
};

/// A refusal unless the sample speaks this build's protocol version (messages.hpp).
inline std::optional<Refusal> wrong_version(std::int32_t version) {
  if (version == protocol_version) return std::nullopt;
  return Refusal{"protocol version " + std::to_string(version) + ", expected " +
                 std::to_string(protocol_version)};
}

/// A wire string as a message's: a null pointer is the empty string.
inline std::string from_wire_string(const char* text) {
  return text ? std::string(text) : std::string();
}

}  // namespace bikeofc::protocol::wire
