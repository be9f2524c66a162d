#pragma once
// The checks of a spec's top-level values, each adding one SpecError per broken rule that
// names the field, its value and what is allowed: integers, numbers, choices, free text and
// the values of registry parameters. The errors of one submission are collected in an Errors,
// so that a user fixes a spec in one round.

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/core/point_spec.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "parameters.hpp"

namespace bikeofc::spec::detail {

/// The errors found so far in a submission, in the order they were found.
class Errors {
 public:
  void add(std::string pointer, std::string message) {
    errors_.push_back({std::move(pointer), std::move(message)});
  }
  std::size_t size() const { return errors_.size(); }
  std::vector<SpecError>& list() { return errors_; }

 private:
  std::vector<SpecError> errors_;
};

/// Core's registry entry `name`, which must exist.
const Parameter& registry_entry(std::string_view name);

/// Adds the error for a key that is not one of `allowed` (unknown_name_message).
void report_unknown(const std::string& pointer, std::string_view key, std::string_view what,
                    const std::vector<std::string_view>& allowed, Errors& errors);

/// An integer in [low, high]; a float with an integral value counts (as in JSON Schema).
/// `limit`: the SpecLimits member that sets `high`, named when the value is over it.
std::optional<std::int64_t> read_integer(const nlohmann::json& value, const std::string& pointer,
                                         std::string_view name, std::int64_t low, std::int64_t high,
                                         Errors& errors, std::string_view limit = {});

std::optional<double> read_number(const nlohmann::json& value, const std::string& pointer,
                                  std::string_view name, const Range& range, Errors& errors);

std::optional<std::string> read_choice(const nlohmann::json& value, const std::string& pointer,
                                       std::string_view name,
                                       const std::vector<std::string_view>& choices,
                                       Errors& errors);

/// Checks a free-text field: a string of well-formed UTF-8, at most `max_length` characters
/// (code points, not bytes), without control characters (tab and newlines allowed with
/// `allow_layout`, for a description); a name must not be empty.
bool check_text(const nlohmann::json& value, const std::string& pointer, std::string_view name,
                std::size_t max_length, bool allow_layout, Errors& errors);

/// Checks one value of a parameter (a top-level field, a parameters entry or one value of an
/// axis) by its registry entry.
bool check_parameter_value(const Parameter& parameter, const nlohmann::json& value,
                           const std::string& pointer, Errors& errors);

/// Applies a value that check_parameter_value accepted.
void apply_parameter_value(const Parameter& parameter, const nlohmann::json& value,
                           core::PointSpec& point);

}  // namespace bikeofc::spec::detail
