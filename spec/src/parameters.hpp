#pragma once
// The point parameters of an experiment spec (experiment_spec.hpp): their types, allowed
// values and where each lives in core::PointSpec. One table, used by the parser, the point
// JSON and the storage columns, so that the names and ranges are written down once.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/core/point_spec.hpp"

namespace bikeofc::spec::detail {

/// An interval of allowed numbers; infinite ends are written as +-infinity.
struct Range {
  double low;
  bool low_open;
  double high;
  bool high_open;
  bool contains(double value) const;
  std::string describe() const;  // "(0, 10]", ">= 0", "> 0"
};

enum class ParameterType { number, choice };

struct Parameter {
  std::string_view name;
  ParameterType type;
  Range range;                            // numbers only
  std::vector<std::string_view> choices;  // choices only
  // Exactly one pair is set, by type. For "noise", get_number returns the common amplitude
  // of the three noise_* (NaN when they differ).
  void (*set_number)(core::PointSpec&, double);
  double (*get_number)(const core::PointSpec&);
  void (*set_choice)(core::PointSpec&, std::string_view);
  std::string_view (*get_choice)(const core::PointSpec&);
};

/// Every point parameter, in the order of experiment_spec.hpp.
const std::vector<Parameter>& parameters();
const Parameter* find_parameter(std::string_view name);

/// The closest name of `candidates` within two edits, for "did you mean" hints.
std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string_view>& candidates);

/// "\"a\", \"b\" or \"c\"".
std::string quoted_list(const std::vector<std::string_view>& names);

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

// Enum strings (the spec's and the point JSON's spelling).
std::string_view model_name(core::ModelKind kind);
std::optional<core::ModelKind> parse_model(std::string_view name);
std::string_view integrator_name(core::IntegratorKind kind);
std::optional<core::IntegratorKind> parse_integrator(std::string_view name);

}  // namespace bikeofc::spec::detail
