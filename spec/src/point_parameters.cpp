// The point parameters of an experiment that are not swept (experiment_sections.hpp):
// "parameters", and which of them the experiment's controllers have.

#include <set>

#include "experiment_sections.hpp"

namespace bikeofc::spec::detail {

using nlohmann::json;

std::vector<const json*> read_base_parameters(const ExperimentObject& object) {
  std::vector<const json*> base_values(core::parameters().size(), nullptr);
  const json* parameters = object.optional("parameters");
  if (parameters == nullptr) return base_values;
  if (!parameters->is_object()) {
    object.errors.add(object.at("parameters"), "parameters = " + show(*parameters) +
                                                   ": must be an object of parameter values");
    return base_values;
  }
  for (const auto& [key, value] : parameters->items()) {
    const std::string pointer = pointer_child(object.at("parameters"), key);
    const Parameter* parameter = find_point_parameter(key);
    if (parameter == nullptr) {
      report_unknown(pointer, key, "parameter", point_parameter_names_view(), object.errors);
    } else if (check_parameter_value(*parameter, value, pointer, object.errors)) {
      base_values[parameter_index(parameter)] = &value;
    }
  }
  return base_values;
}

/// The controller's law decides which parameters a point has (core::Parameter::controller_only):
/// a parameter of one controller, given in parameters or as an axis, is refused when some point
/// of the experiment has the other controller. Checked once for the experiment, before any
/// point is resolved.
void check_controller_parameters(const ExperimentObject& object, const core::PointSpec& base,
                                 const std::vector<const json*>& base_values,
                                 const std::vector<Axis>& axes) {
  const auto& table = core::parameters();
  const Parameter& controller = registry_entry("controller");
  // The controllers of the experiment's points, and where they come from.
  std::set<std::string> controllers{std::string(controller.get_choice(base))};
  std::string source = "the experiment's controller is";
  if (const json* value = base_values[parameter_index(&controller)]) {
    controllers = {value->get<std::string>()};
  }
  for (const Axis& axis : axes) {
    if (axis.parameter != &controller) continue;
    controllers.clear();
    for (std::int64_t i = 0; i < axis.size(); ++i)
      controllers.insert(axis.value(i).get<std::string>());
    source = "the sweep axis controller has";
  }
  auto check = [&](const Parameter& parameter, const std::string& pointer) {
    if (!parameter.controller_only) return;
    const std::string own = core::to_string(*parameter.controller_only);
    for (const std::string& other : controllers) {
      if (other == own) continue;
      object.errors.add(pointer, parameter.not_applicable_message(other, source));
      return;
    }
  };
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (base_values[i] != nullptr)
      check(table[i], pointer_child(object.at("parameters"), table[i].name));
  }
  for (const Axis& axis : axes) check(*axis.parameter, axis.pointer);
}

}  // namespace bikeofc::spec::detail
