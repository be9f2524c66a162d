#include "experiment_captions.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "bikeofc/core/parameter_registry.hpp"

namespace bikeofc::cli {

std::string fixed_parameters(const storage::ExperimentRow& experiment) {
  const nlohmann::json spec = nlohmann::json::parse(experiment.spec_json);
  std::string text = "fixed: model " + spec.value("model", std::string("sdp"));
  const nlohmann::json parameters = spec.value("parameters", nlohmann::json::object());
  for (const auto& [name, value] : parameters.items()) {
    if (std::find(experiment.axes.begin(), experiment.axes.end(), name) != experiment.axes.end())
      continue;
    const core::Parameter* parameter = core::find_parameter(name);
    const std::string unit = parameter ? std::string(parameter->unit) : std::string();
    text += ", " + name + " " + (value.is_string() ? value.get<std::string>() : value.dump()) +
            (unit.empty() || value.is_string() ? "" : " " + unit);
  }
  if (spec.contains("dt")) text += ", dt " + spec["dt"].dump() + " s";
  return text;
}

}  // namespace bikeofc::cli
