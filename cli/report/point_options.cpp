#include "point_options.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "bikeofc/core/parameter_registry.hpp"
#include "usage_error.hpp"

namespace bikeofc::cli {
namespace {

// A registry name as an option: speed_fraction is --speed-fraction.
std::string option_name(std::string_view field) {
  std::string name = "--" + std::string(field);
  for (char& c : name) {
    if (c == '_') c = '-';
  }
  return name;
}

std::string shortest(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

// "<help> A number in (0, 20] [m/s]; default 4.3."
std::string help_text(const core::Parameter& parameter) {
  const core::PointSpec defaults = parameter.default_point();
  std::string text(parameter.help);
  switch (parameter.type) {
    case core::ParameterType::number:
      text += " A number in " + parameter.range.describe();
      break;
    case core::ParameterType::integer:
      text += " An integer in " + parameter.range.describe();
      break;
    case core::ParameterType::choice:
      text += " One of the names shown";
      break;
  }
  if (!parameter.unit.empty()) text += " [" + std::string(parameter.unit) + "]";
  text += "; default ";
  text += parameter.is_numeric() ? shortest(parameter.get_number(defaults))
                                 : std::string(parameter.get_choice(defaults));
  return text + ".";
}

}  // namespace

PointOptions::PointOptions()
    : numbers(core::parameters().size()),
      integers(core::parameters().size()),
      choices(core::parameters().size()) {}

void add_point_options(CLI::App& command, PointOptions& options) {
  const auto& table = core::parameters();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const core::Parameter& parameter = table[i];
    const std::string name = option_name(parameter.name);
    switch (parameter.type) {
      case core::ParameterType::number:
        command.add_option(name, options.numbers[i], help_text(parameter));
        break;
      case core::ParameterType::integer:
        command.add_option(name, options.integers[i], help_text(parameter));
        break;
      case core::ParameterType::choice: {
        // By name only: no number stands for a choice.
        const std::vector<std::string> names(parameter.choices.begin(), parameter.choices.end());
        command.add_option(name, options.choices[i], help_text(parameter))
            ->check(CLI::IsMember(names));
        break;
      }
    }
  }
}

core::PointSpec resolve_point(const PointOptions& options) {
  core::PointSpec spec;
  const auto& table = core::parameters();
  // The controller first: it decides which of the other options the point has.
  const core::Parameter* controller = core::find_parameter("controller");
  const std::size_t controller_index = static_cast<std::size_t>(controller - table.data());
  if (options.choices[controller_index])
    controller->set_choice(spec, *options.choices[controller_index]);
  for (std::size_t i = 0; i < table.size(); ++i) {
    const core::Parameter& parameter = table[i];
    const bool given = options.numbers[i] || options.integers[i] || options.choices[i];
    if (given && !parameter.applies_to(spec))
      throw UsageError(option_name(parameter.name) + ": " + parameter.not_applicable_message(spec));
    if (options.numbers[i]) {
      // A shorthand's own range ("noise" > 0) is checked here; what it sets, by validate().
      if (parameter.shorthand && !parameter.range.contains(*options.numbers[i])) {
        throw UsageError(option_name(parameter.name) + ": " + std::string(parameter.name) + " = " +
                         shortest(*options.numbers[i]) + ": must be in " +
                         parameter.range.describe());
      }
      parameter.set_number(spec, *options.numbers[i]);
    }
    if (options.integers[i]) {
      const double value = static_cast<double>(*options.integers[i]);
      if (!parameter.range.contains(value)) {
        throw UsageError(option_name(parameter.name) + ": " + std::string(parameter.name) + " = " +
                         std::to_string(*options.integers[i]) + ": must be in " +
                         parameter.range.describe());
      }
      parameter.set_number(spec, value);
    }
    if (options.choices[i]) parameter.set_choice(spec, *options.choices[i]);
  }
  const std::vector<core::FieldError> errors = core::validate(spec);
  if (!errors.empty()) {
    const core::FieldError& first = errors.front();
    throw UsageError(option_name(first.field) + ": " + first.message);
  }
  return spec;
}

}  // namespace bikeofc::cli
