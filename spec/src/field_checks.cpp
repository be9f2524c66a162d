// The checks of a spec's top-level values (field_checks.hpp).

#include "field_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bikeofc/core/check.hpp"
#include "field_reader.hpp"
#include "text_rules.hpp"

namespace bikeofc::spec::detail {

using nlohmann::json;

const Parameter& registry_entry(std::string_view name) {
  const Parameter* parameter = core::find_parameter(name);
  BIKEOFC_CHECK(parameter != nullptr, "no parameter " + std::string(name) + " in the registry");
  return *parameter;
}

void report_unknown(const std::string& pointer, std::string_view key, std::string_view what,
                    const std::vector<std::string_view>& allowed, Errors& errors) {
  errors.add(pointer, unknown_name_message(key, what, allowed));
}

std::optional<std::int64_t> read_integer(const json& value, const std::string& pointer,
                                         std::string_view name, std::int64_t low, std::int64_t high,
                                         Errors& errors, std::string_view limit) {
  const std::string range = closed_range(low, high);
  std::optional<std::int64_t> result;
  bool out_of_range = false;
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      out_of_range = true;
    } else {
      result = static_cast<std::int64_t>(v);
    }
  } else if (value.is_number_integer()) {
    result = value.get<std::int64_t>();
  } else if (value.is_number_float()) {
    const double v = value.get<double>();
    if (std::isfinite(v) && v == std::floor(v)) {
      if (std::fabs(v) >= 9.2e18) {
        out_of_range = true;
      } else {
        result = static_cast<std::int64_t>(v);
      }
    }
  }
  if (!result && !out_of_range) {
    errors.add(pointer, std::string(name) + " = " + show(value) + ": must be an integer in " +
                            range + " (got " + type_name(value) + ")");
    return std::nullopt;
  }
  if (out_of_range || *result < low || *result > high) {
    const bool over_limit =
        !limit.empty() && (out_of_range ? value.get<double>() > 0 : *result > high);
    errors.add(pointer, std::string(name) + " = " + show(value) + ": must be in " + range +
                            (over_limit ? " (more than the limit " + std::string(limit) + " = " +
                                              std::to_string(high) + ")"
                                        : ""));
    return std::nullopt;
  }
  return result;
}

std::optional<double> read_number(const json& value, const std::string& pointer,
                                  std::string_view name, const Range& range, Errors& errors) {
  if (!value.is_number()) {
    errors.add(pointer, std::string(name) + " = " + show(value) + ": must be a number " +
                            range.describe() + " (got " + type_name(value) + ")");
    return std::nullopt;
  }
  const double v = value.get<double>();
  if (!range.contains(v)) {
    errors.add(
        pointer,
        std::string(name) + " = " + show(value) + ": must be " +
            (range.describe().front() == '[' || range.describe().front() == '(' ? "in " : "") +
            range.describe());
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> read_choice(const json& value, const std::string& pointer,
                                       std::string_view name,
                                       const std::vector<std::string_view>& choices,
                                       Errors& errors) {
  if (!value.is_string() ||
      std::find(choices.begin(), choices.end(), value.get<std::string>()) == choices.end()) {
    errors.add(pointer, not_one_of_message(value, name, choices));
    return std::nullopt;
  }
  return value.get<std::string>();
}

bool check_text(const json& value, const std::string& pointer, std::string_view name,
                std::size_t max_length, bool allow_layout, Errors& errors) {
  const std::string rule = std::string(allow_layout ? "a string" : "a non-empty string") +
                           " of at most " + std::to_string(max_length) +
                           " characters, without control characters" +
                           (allow_layout ? " other than tab and newlines" : "");
  const std::string field(name);
  if (!value.is_string()) {
    errors.add(pointer, field + " = " + show(value) + ": must be " + rule + " (got " +
                            type_name(value) + ")");
    return false;
  }
  const std::string& text = value.get_ref<const std::string&>();
  const auto length = utf8_length(text);
  if (!length) {
    errors.add(pointer, field + ": is not well-formed UTF-8; must be " + rule);
    return false;
  }
  if ((!allow_layout && *length == 0) || *length > max_length) {
    errors.add(pointer, field + " has " + std::to_string(*length) + " characters: must be " + rule);
    return false;
  }
  if (const auto control = first_control_character(text, allow_layout)) {
    errors.add(pointer, field + " = " + show(value) + ": contains the control character " +
                            *control + "; must be " + rule);
    return false;
  }
  return true;
}

bool check_parameter_value(const Parameter& parameter, const json& value,
                           const std::string& pointer, Errors& errors) {
  switch (parameter.type) {
    case ParameterType::choice:
      return read_choice(value, pointer, parameter.name, parameter.choices, errors).has_value();
    case ParameterType::integer:
      return read_integer(value, pointer, parameter.name,
                          static_cast<std::int64_t>(parameter.range.low),
                          static_cast<std::int64_t>(parameter.range.high), errors)
          .has_value();
    case ParameterType::number:
      return read_number(value, pointer, parameter.name, parameter.range, errors).has_value();
  }
  return false;
}

/// Applies a value that check_parameter_value accepted.
void apply_parameter_value(const Parameter& parameter, const json& value, core::PointSpec& point) {
  if (parameter.is_numeric()) {
    parameter.set_number(point, value.get<double>());
  } else {
    parameter.set_choice(point, value.get_ref<const std::string&>());
  }
}

}  // namespace bikeofc::spec::detail
