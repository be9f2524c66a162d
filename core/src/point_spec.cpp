// Range checks of a sweep point, in one place: the CLI, the spec parser and the worker all
// rely on them, so a value that passes here can be simulated.

#include "bikeofc/core/point_spec.hpp"

#include <cmath>
#include <sstream>
#include <utility>

namespace bikeofc::core {
namespace {

class RangeChecker {
 public:
  explicit RangeChecker(std::vector<FieldError>& errors) : errors_(errors) {}

  // Open or closed interval check; `low_open`/`high_open` say which ends are excluded.
  void check(const char* field, double value, double low, double high, bool low_open,
             bool high_open) {
    const bool ok = std::isfinite(value) && (low_open ? value > low : value >= low) &&
                    (high_open ? value < high : value <= high);
    if (ok) return;
    std::ostringstream message;
    message.precision(10);
    message << field << " = " << value << ": must be in " << (low_open ? "(" : "[") << low << ", "
            << high << (high_open ? ")" : "]");
    errors_.push_back({field, message.str()});
  }
  void positive(const char* field, double value, double high) {
    check(field, value, 0.0, high, true, false);
  }
  void non_negative(const char* field, double value, double high) {
    check(field, value, 0.0, high, false, false);
  }

 private:
  std::vector<FieldError>& errors_;
};

}  // namespace

int delay_intervals(double delay, double control_interval) {
  return static_cast<int>(std::lround(delay / control_interval));
}

std::vector<FieldError> validate(const PointSpec& spec) {
  std::vector<FieldError> errors;
  RangeChecker range(errors);
  const ModelSpec& model = spec.model;
  range.positive("speed", model.speed, 20.0);
  range.positive("gravity", model.gravity, 100.0);
  range.non_negative("damping_ratio", model.joints.damping_ratio, 10.0);
  range.positive("time_constant", model.joints.time_constant, 10.0);

  const ControllerSpec& controller = spec.controller;
  // Motor noise may be zero; the sensor noise may not, since the learned sensor covariance
  // is the "R" of the Kalman DARE and must be positive definite.
  range.non_negative("noise_steer", controller.noise.steer, 10.0);
  range.non_negative("noise_hip", controller.noise.hip, 10.0);
  range.positive("noise_sensor", controller.noise.sensor, 10.0);
  range.positive("motor_fraction", controller.motor_fraction, 1000.0);
  range.positive("sensor_fraction", controller.sensor_fraction, 1000.0);
  range.positive("speed_fraction", controller.speed_fraction, 10.0);
  range.non_negative("cost_steer", controller.cost.steer, 1e6);
  range.non_negative("cost_upper_body", controller.cost.upper_body, 1e6);
  range.non_negative("cost_cog_lower", controller.cost.cog_lower, 1e6);
  range.non_negative("cost_cog_upper", controller.cost.cog_upper, 1e6);
  range.positive("effort_steer", controller.cost.effort_steer, 1e6);
  range.positive("effort_hip", controller.cost.effort_hip, 1e6);
  const TrialSettings& trial = spec.trial;
  // MODEL.md section 5: delays in [0, 2] s, and no more intervals than the delay lines hold.
  range.non_negative("motor_delay", controller.motor_delay, 2.0);
  range.non_negative("sensory_delay", controller.sensory_delay, 2.0);
  // [W]'s rider: its gains as finite numbers of a plausible magnitude (both signs: [W]'s kh
  // are negative), its four delays as the OFC's.
  const PdRider& rider = controller.rider;
  const std::pair<const char*, double> gains[] = {
      {"kh0", rider.gains.kh0}, {"kh1", rider.gains.kh1}, {"kh2", rider.gains.kh2},
      {"kh3", rider.gains.kh3}, {"kh4", rider.gains.kh4}, {"kb1", rider.gains.kb1},
      {"kb2", rider.gains.kb2}, {"kb3", rider.gains.kb3}, {"kb4", rider.gains.kb4}};
  for (const auto& [field, gain] : gains) range.check(field, gain, -1e4, 1e4, false, false);
  const std::pair<const char*, double> rider_delays[] = {{"tau1", rider.delays.tau1},
                                                         {"tau2", rider.delays.tau2},
                                                         {"tau3", rider.delays.tau3},
                                                         {"tau4", rider.delays.tau4}};
  for (const auto& [field, delay] : rider_delays) range.non_negative(field, delay, 2.0);
  if (controller.kind == ControllerKind::pd_delay && model.kind != ModelKind::sdp) {
    // The SDP's lean equations see the steering angle only (through alpha(delta)); the BDP's
    // also see its rate and acceleration, which an imposed delayed steering angle would turn
    // into a neutral delay equation with impulses at every sample.
    errors.push_back({"controller", "controller = pd_delay: needs model \"sdp\" (the steering angle is imposed, "
                                    "and the BDP's lean equation also needs its rate and acceleration)"});
  }
  if (std::isfinite(trial.dt) && trial.dt > 0 && trial.dt <= 0.1) {
    const std::pair<const char*, double> delays[] = {{"motor_delay", controller.motor_delay},
                                                     {"sensory_delay", controller.sensory_delay},
                                                     {"tau1", rider.delays.tau1},
                                                     {"tau2", rider.delays.tau2},
                                                     {"tau3", rider.delays.tau3},
                                                     {"tau4", rider.delays.tau4}};
    for (const auto& [field, delay] : delays) {
      if (!(std::isfinite(delay) && delay >= 0 && delay <= 2.0)) continue;
      // The rider's delays fill delay lines only when the rider steers (pd_delay); an OFC
      // point carries subject A's defaults, which must not refuse its dt.
      if (std::string_view(field).starts_with("tau") && controller.kind != ControllerKind::pd_delay) continue;
      const int intervals = delay_intervals(delay, trial.control_interval());
      if (intervals <= max_delay_intervals) continue;
      std::ostringstream message;
      message.precision(10);
      message << field << " = " << delay << ": is " << intervals << " control intervals of h = 2 dt = "
              << trial.control_interval() << " s; at most " << max_delay_intervals
              << " are supported (delay <= " << max_delay_intervals * trial.control_interval() << " s)";
      errors.push_back({field, message.str()});
    }
  }

  range.positive("dt", trial.dt, 0.1);
  range.positive("duration", trial.duration, 3600.0);
  if (std::isfinite(trial.duration) && std::isfinite(trial.dt) && trial.dt > 0 &&
      trial.duration < trial.control_interval()) {
    errors.push_back({"duration", "duration = " + std::to_string(trial.duration) +
                                      ": must be at least one control interval (2 dt)"});
  }
  range.check("substeps", trial.rk4_substeps, 1, 1000, false, false);
  range.check("rtol", trial.relative_tolerance, 1e-12, 0.1, false, false);
  range.check("atol", trial.absolute_tolerance, 1e-15, 0.1, false, false);
  range.positive("max_curvature", trial.max_curvature, 100.0);
  range.positive("max_steer_angle", trial.max_steer_angle, 1.5707963267948966);
  range.check("initial_lean", trial.initial_lean, -0.5, 0.5, false, false);
  return errors;
}

}  // namespace bikeofc::core
