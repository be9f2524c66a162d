#pragma once
// The errors a spec is refused with (empty when it is accepted), for the spec tests.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::spec::spec_test {

/// The errors of parse_experiment(document, limits).
inline std::vector<SpecError> errors_of(const nlohmann::json& document,
                                        const SpecLimits& limits = {}) {
  try {
    parse_experiment(document, limits);
  } catch (const SpecInvalid& invalid) {
    return invalid.errors();
  }
  return {};
}

/// The errors of parse_spec_text(text, limits).
inline std::vector<SpecError> errors_of_text(const std::string& text,
                                             const SpecLimits& limits = {}) {
  try {
    parse_spec_text(text, limits);
  } catch (const SpecInvalid& invalid) {
    return invalid.errors();
  }
  return {};
}

/// The errors one a line, for a failing test's message.
inline std::string describe(const std::vector<SpecError>& errors) {
  std::string text;
  for (const auto& e : errors) text += "  " + e.pointer + ": " + e.message + "\n";
  return text;
}

}  // namespace bikeofc::spec::spec_test
