// Axis labels and scales of the sweepable parameters (axis_label.hpp).

#include "axis_label.hpp"

#include <algorithm>
#include <map>

#include "bikeofc/core/parameter_registry.hpp"
#include "gnuplot.hpp"

namespace bikeofc::cli {

std::string axis_label(const std::string& axis) {
  static const std::map<std::string, std::string> labels{
      {"noise", "noise amplitude c"},
      {"noise_steer", "steering noise amplitude c_{/Symbol d}"},
      {"noise_hip", "hip noise amplitude c_{/Symbol f}"},
      {"noise_sensor", "sensor noise amplitude c_y"},
      {"motor_fraction", "learned motor noise fraction f_{motor}"},
      {"sensor_fraction", "learned sensor noise fraction f_{sensor}"},
      {"speed_fraction", "internal model speed / actual speed"},
      {"speed", "forward speed v [m/s]"},
      {"motor_delay", "motor delay [s]"},
      {"sensory_delay", "sensory delay [s]"},
      {"kb1", "k_{b1} [m^2/s^2]"},
      {"kb2", "k_{b2} [m^2/s]"},
      {"kb3", "k_{b3} [m^2/s^2]"},
      {"kb4", "k_{b4} [m^2/s]"},
      {"tau1", "{/Symbol t}_1 [s]"},
      {"tau2", "{/Symbol t}_2 [s]"},
      {"tau3", "{/Symbol t}_3 [s]"},
      {"tau4", "{/Symbol t}_4 [s]"},
      {"steering_actuation_delay", "added steering actuation delay {/Symbol t}_s [s]"}};
  const auto found = labels.find(axis);
  if (found != labels.end()) return found->second;
  // Any other parameter: its name as written, with the registry's unit.
  const core::Parameter* parameter = core::find_parameter(axis);
  const std::string unit = parameter ? std::string(parameter->unit) : std::string();
  return gnuplot_plain(axis) + (unit.empty() ? "" : " [" + gnuplot_plain(unit) + "]");
}

bool is_log_spaced(const nlohmann::json& spec, const std::string& axis,
                   const std::vector<double>& values) {
  const nlohmann::json* sweep = spec.contains("sweep") ? &spec["sweep"] : nullptr;
  if (sweep && sweep->contains(axis) && (*sweep)[axis].is_object() &&
      (*sweep)[axis].contains("logspace"))
    return true;
  if (values.empty()) return false;
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  return *low > 0 && *high / *low > 20.0;
}

}  // namespace bikeofc::cli
