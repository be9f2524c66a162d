#pragma once
// The spec's view of core's parameter registry (bikeofc/core/parameter_registry.hpp), and the
// helpers its messages share: names, "did you mean" hints, values shown as written.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/core/parameter_registry.hpp"

namespace bikeofc::spec::detail {

using core::Parameter;
using core::ParameterType;
using core::Range;

/// The point parameters (the sweepable entries of core's registry, core/parameter_registry.hpp):
/// the keys of "parameters", of "sweep" axes and of point JSON, in the registry's order.
const std::vector<std::string_view>& point_parameter_names_view();
/// The point parameter named `name` (a sweepable registry entry), or nullptr.
const Parameter* find_point_parameter(std::string_view name);
/// The index of `parameter` in core::parameters().
std::size_t parameter_index(const Parameter* parameter);

/// The closest name of `candidates` within two edits, for "did you mean" hints.
std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string_view>& candidates);

/// "\"a\", \"b\" or \"c\"".
std::string quoted_list(const std::vector<std::string_view>& names);

/// The message for a key that is not one of `allowed`: "unknown <what> \"<key>\"", with the
/// closest allowed name as a hint, or else the allowed names.
std::string unknown_name_message(std::string_view key, std::string_view what,
                                 const std::vector<std::string_view>& allowed);
/// The message for a required field `key` that is missing.
std::string missing_field_message(std::string_view key);
/// The message for a value that is not one of `choices`: "<name> = <value>: must be one of ...".
std::string not_one_of_message(const nlohmann::json& value, std::string_view name,
                               const std::vector<std::string_view>& choices);

/// A JSON value as the user wrote it, for messages: 0.1, "ten", [1,2].
std::string show(const nlohmann::json& value);
/// The JSON type's name for messages: "a string", "a boolean", ...
std::string type_name(const nlohmann::json& value);

/// The innermost field of a JSON pointer whose rule the spec knows (a point parameter or a
/// numeric top-level field: "/sweep/noise/linspace/1" is "noise"), and that rule as a
/// phrase ("a number in (0, 10]"); both empty when there is none. For messages about a
/// value that could not even be read (an overflowing number, a NaN).
std::string field_name_at(std::string_view pointer);
std::string allowed_values_at(std::string_view pointer);

/// "/a/b" + "/" + key with ~ and / escaped as RFC 6901 says.
std::string pointer_child(const std::string& pointer, std::string_view key);
std::string pointer_child(const std::string& pointer, std::size_t index);

}  // namespace bikeofc::spec::detail
