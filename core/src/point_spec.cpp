// Range checks of a sweep point, in one place: the CLI, the spec parser and the worker all
// rely on them, so a value that passes here can be simulated. Each parameter's range is the
// registry's (parameter_registry.cpp); the rules between parameters are below.

#include "bikeofc/core/point_spec.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "bikeofc/core/parameter_registry.hpp"

namespace bikeofc::core {
namespace {

// "speed_fraction = -1: must be in (0, 10]".
std::string range_message(std::string_view field, double value, const Range& range) {
  std::ostringstream message;
  message.precision(10);
  message << field << " = " << value << ": must be in " << (range.low_open ? "(" : "[") << range.low
          << ", " << range.high << (range.high_open ? ")" : "]");
  return message.str();
}

}  // namespace

int delay_intervals(double delay, double control_interval) {
  return static_cast<int>(std::lround(delay / control_interval));
}

std::vector<FieldError> validate(const PointSpec& spec) {
  std::vector<FieldError> errors;
  // Each parameter's own range (parameter_registry.cpp), for the parameters the point has. A
  // shorthand is checked through the values it sets.
  for (const Parameter& parameter : parameters()) {
    if (!parameter.is_numeric() || parameter.shorthand || !parameter.applies_to(spec)) continue;
    const double value = parameter.get_number(spec);
    if (!parameter.range.contains(value)) {
      errors.push_back(
          {std::string(parameter.name), range_message(parameter.name, value, parameter.range)});
    }
  }

  // The rules that tie parameters together, all here.
  const ModelSpec& model = spec.model;
  const ControllerSpec& controller = spec.controller;
  const TrialSettings& trial = spec.trial;
  if (controller.kind() == ControllerKind::pd_delay && model.kind == ModelKind::bdp) {
    // The SDP's lean equations see the steering angle only (through alpha(delta)), and the
    // bikebot's its rate as well, which the trial imposes as a ramp (MODEL.md section 7); the
    // BDP's also see its acceleration, which an imposed delayed steering angle would turn
    // into impulses at every sample.
    errors.push_back(
        {"controller",
         "controller = pd_delay: needs model \"sdp\" or \"bikebot\" (the steering "
         "angle is imposed, and the BDP's lean equation also needs its acceleration)"});
  }
  if (controller.kind() == ControllerKind::ofc && model.kind == ModelKind::bikebot) {
    // [M]'s OFC acts through the steering torque, which the bikebot does not model ([W]
    // impose the steering angle), and its LQG design would need a linearisation in those
    // inputs.
    errors.push_back({"model",
                      "model = bikebot: needs controller \"pd_delay\" (the bikebot's steering "
                      "angle is imposed, as [W] do; it has no steering torque for the OFC)"});
  }
  // MODEL.md section 5: no more intervals than the delay lines hold.
  if (std::isfinite(trial.dt) && trial.dt > 0 && trial.dt <= 0.1) {
    std::vector<std::pair<const char*, double>> delays;
    if (controller.kind() == ControllerKind::ofc) {
      delays = {{"motor_delay", controller.ofc().motor_delay},
                {"sensory_delay", controller.ofc().sensory_delay}};
    } else {
      // The steering paths with the actuation delay added, as the loop runs them.
      const PdRiderDelays tau = controller.pd_rider().delayed_rider().delays;
      delays = {{"tau1", tau.tau1}, {"tau2", tau.tau2}, {"tau3", tau.tau3}, {"tau4", tau.tau4}};
    }
    for (const auto& [field, delay] : delays) {
      if (!(std::isfinite(delay) && delay >= 0 && delay <= 2.0)) continue;
      const int intervals = delay_intervals(delay, trial.control_interval());
      if (intervals <= max_delay_intervals) continue;
      std::ostringstream message;
      message.precision(10);
      message << field << " = " << delay << ": is " << intervals
              << " control intervals of h = 2 dt = " << trial.control_interval() << " s; at most "
              << max_delay_intervals
              << " are supported (delay <= " << max_delay_intervals * trial.control_interval()
              << " s)";
      errors.push_back({field, message.str()});
    }
  }
  if (std::isfinite(trial.duration) && std::isfinite(trial.dt) && trial.dt > 0 &&
      trial.duration < trial.control_interval()) {
    errors.push_back({"duration", "duration = " + std::to_string(trial.duration) +
                                      ": must be at least one control interval (2 dt)"});
  }
  return errors;
}

std::string describe(const std::vector<FieldError>& errors) {
  std::string text;
  for (const FieldError& error : errors) {
    if (!text.empty()) text += "; ";
    text += error.message;
  }
  return text;
}

void throw_if_invalid(const PointSpec& spec) {
  const std::vector<FieldError> errors = validate(spec);
  if (!errors.empty()) throw std::invalid_argument(describe(errors));
}

}  // namespace bikeofc::core
