#pragma once
// Reads the fields of a spec's nested objects (threshold, boundary), adding one SpecError per
// broken rule that names the field, its value and what is allowed.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/spec/experiment_spec.hpp"
#include "parameters.hpp"

namespace bikeofc::spec::detail {

/// A bound as a person writes it: 0, 1, 0.098 (nlohmann's dump writes 0.0 and 1.0).
std::string bound(double value);
/// "[low, high]".
std::string closed_range(std::int64_t low, std::int64_t high);

/// The reader of one nested object at `pointer`, collecting its errors.
class Reader {
 public:
  Reader(const std::string& pointer, std::vector<SpecError>& errors)
      : pointer_(pointer), errors_(errors) {}

  void add(const std::string& pointer, std::string message) {
    errors_.push_back({pointer, std::move(message)});
  }
  std::string at(std::string_view key) const { return pointer_child(pointer_, key); }

  /// The field `key` of `object`, or nullptr.
  static const nlohmann::json* field(const nlohmann::json& object, std::string_view key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }
  /// The field `key` of `object` (the object at this reader's pointer), or nullptr: an error,
  /// as it is required.
  const nlohmann::json* require(const nlohmann::json& object, std::string_view key) {
    const nlohmann::json* found = field(object, key);
    if (found == nullptr) add(at(key), missing_field_message(key));
    return found;
  }

  /// A number in the open (open = true) or closed interval between low and high.
  std::optional<double> number(const nlohmann::json& value, const std::string& pointer,
                               std::string_view name, double low, double high, bool open) {
    std::string range(open ? "(" : "[");
    range.append(bound(low)).append(", ").append(bound(high)).append(open ? ")" : "]");
    if (!value.is_number()) {
      add(pointer, std::string(name) + " = " + show(value) + ": must be a number in " + range +
                       " (got " + type_name(value) + ")");
      return std::nullopt;
    }
    const double v = value.get<double>();
    const bool inside = open ? (v > low && v < high) : (v >= low && v <= high);
    if (!inside) {
      add(pointer, std::string(name) + " = " + show(value) + ": must be in " + range);
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::int64_t> integer(const nlohmann::json& value, const std::string& pointer,
                                      std::string_view name, std::int64_t low, std::int64_t high) {
    const std::string range = closed_range(low, high);
    const bool integral = value.is_number_integer() ||
                          (value.is_number_float() && std::isfinite(value.get<double>()) &&
                           value.get<double>() == std::floor(value.get<double>()));
    if (!integral || value.get<double>() < static_cast<double>(low) ||
        value.get<double>() > static_cast<double>(high)) {
      add(pointer, std::string(name) + " = " + show(value) + ": must be an integer in " + range);
      return std::nullopt;
    }
    return static_cast<std::int64_t>(value.get<double>());
  }

  std::optional<std::string> choice(const nlohmann::json& value, const std::string& pointer,
                                    std::string_view name,
                                    const std::vector<std::string_view>& choices) {
    if (!value.is_string() ||
        std::find(choices.begin(), choices.end(), value.get<std::string>()) == choices.end()) {
      add(pointer, not_one_of_message(value, name, choices));
      return std::nullopt;
    }
    return value.get<std::string>();
  }

  void unknown_keys(const nlohmann::json& object, const std::string& pointer, std::string_view what,
                    const std::vector<std::string_view>& allowed) {
    for (const auto& [key, value] : object.items()) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      add(pointer_child(pointer, key), unknown_name_message(key, what, allowed));
    }
  }

 private:
  const std::string& pointer_;
  std::vector<SpecError>& errors_;
};

}  // namespace bikeofc::spec::detail
