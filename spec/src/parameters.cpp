#include "parameters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bikeofc::spec::detail {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above_value = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above_value;
    }
  }
  return row[b.size()];
}

}  // namespace

const std::vector<std::string_view>& point_parameter_names_view() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const Parameter& parameter : core::parameters()) {
      if (parameter.sweepable) out.push_back(parameter.name);
    }
    return out;
  }();
  return names;
}

const Parameter* find_point_parameter(std::string_view name) {
  const Parameter* parameter = core::find_parameter(name);
  return parameter != nullptr && parameter->sweepable ? parameter : nullptr;
}

std::size_t parameter_index(const Parameter* parameter) {
  return static_cast<std::size_t>(parameter - core::parameters().data());
}

std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string_view>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 3;
  for (auto candidate : candidates) {
    const std::size_t distance = edit_distance(name, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = std::string(candidate);
    }
  }
  return best;
}

std::string quoted_list(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += '"';
    out += names[i];
    out += '"';
  }
  return out;
}

std::string unknown_name_message(std::string_view key, std::string_view what,
                                 const std::vector<std::string_view>& allowed) {
  std::string message = "unknown " + std::string(what) + " \"" + std::string(key) + "\"";
  if (auto hint = closest_name(key, allowed)) {
    message += "; did you mean \"" + *hint + "\"?";
  } else {
    message += "; allowed: " + quoted_list(allowed);
  }
  return message;
}

std::string missing_field_message(std::string_view key) {
  return "required field \"" + std::string(key) + "\" is missing";
}

std::string not_one_of_message(const nlohmann::json& value, std::string_view name,
                               const std::vector<std::string_view>& choices) {
  return std::string(name) + " = " + show(value) + ": must be one of " + quoted_list(choices);
}

std::string show(const nlohmann::json& value) {
  // Ill-formed UTF-8 (possible in a document built in code) is shown replaced, not thrown.
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

std::string type_name(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
      return "an integer";
    case nlohmann::json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

std::string pointer_child(const std::string& pointer, std::string_view key) {
  std::string out = pointer;
  out += '/';
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string pointer_child(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

}  // namespace bikeofc::spec::detail
