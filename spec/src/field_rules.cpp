// The rule of the field that a JSON pointer names (parameters.hpp, field_name_at): for
// messages about a value that could not even be read (an overflowing number, a NaN).

#include <algorithm>

#include "experiment_sections.hpp"
#include "field_reader.hpp"

namespace bikeofc::spec::detail {
namespace {

/// The segments of a JSON pointer, unescaped (RFC 6901).
std::vector<std::string> pointer_segments(std::string_view pointer) {
  std::vector<std::string> segments;
  while (pointer.starts_with('/')) {
    pointer.remove_prefix(1);
    const std::size_t end = std::min(pointer.find('/'), pointer.size());
    std::string segment;
    for (std::size_t i = 0; i < end; ++i) {
      if (pointer[i] == '~' && i + 1 < end && (pointer[i + 1] == '0' || pointer[i + 1] == '1')) {
        segment += pointer[i + 1] == '0' ? '~' : '/';
        ++i;
      } else {
        segment += pointer[i];
      }
    }
    segments.push_back(std::move(segment));
    pointer.remove_prefix(end);
  }
  return segments;
}

/// The innermost segment of `pointer` that names a field with a known rule, and that rule.
std::pair<std::string, std::string> field_rule_at(std::string_view pointer) {
  const auto segments = pointer_segments(pointer);
  for (std::size_t i = segments.size(); i-- > 0;) {
    const std::string& name = segments[i];
    if (const Parameter* parameter = core::find_parameter(name)) {
      switch (parameter->type) {
        case ParameterType::choice:
          return {name, "one of " + quoted_list(parameter->choices)};
        case ParameterType::integer:
          return {name, "an integer in " + parameter->range.describe()};
        case ParameterType::number: {
          const std::string range = parameter->range.describe();
          return {name,
                  (range.front() == '(' || range.front() == '[' ? "a number in " : "a number ") +
                      range};
        }
      }
    }
    for (const auto& field : kIntegerFields) {
      if (name == field.name) {
        return {name, "an integer in " + closed_range(field.low, field.high)};
      }
    }
  }
  return {"", ""};
}

}  // namespace

std::string field_name_at(std::string_view pointer) { return field_rule_at(pointer).first; }
std::string allowed_values_at(std::string_view pointer) { return field_rule_at(pointer).second; }

}  // namespace bikeofc::spec::detail
