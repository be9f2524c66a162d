#include "point_options.hpp"

#include <map>
#include <string>

#include "commands.hpp"

namespace bikeofc::cli {
namespace {

template <typename Enum>
CLI::CheckedTransformer choices(std::map<std::string, Enum> names) {
  return CLI::CheckedTransformer(std::move(names), CLI::ignore_case);
}

// The core names fields as the experiment spec does ("speed_fraction"); on the command line
// they are options ("--speed-fraction").
std::string option_name(std::string field) {
  for (char& c : field) {
    if (c == '_') c = '-';
  }
  if (field == "noise-steer" || field == "noise-hip" || field == "noise-sensor") return "--noise";
  if (field == "kalman-form") return "--kalman";
  if (field == "delay-compensation") return "--compensation";
  return "--" + field;
}

}  // namespace

void add_model_options(CLI::App& command, PointOptions& options) {
  core::PointSpec& s = options.spec;
  command.add_option("--model", s.model.kind, "Plant: sdp (steered double pendulum) or bdp (benchmark double pendulum)")
      ->transform(choices<core::ModelKind>({{"sdp", core::ModelKind::sdp}, {"bdp", core::ModelKind::bdp}}))
      ->capture_default_str();
  command.add_option("--speed", s.model.speed, "Forward speed of the plant v [m/s], in (0, 20]")->capture_default_str();
  command.add_option("--speed-fraction", s.controller.speed_fraction,
                     "Internal model speed as a fraction of v, in (0, 10]")->capture_default_str();
  command.add_option("--noise", options.noise,
                     "Noise amplitude c of the steering, hip and sensor noise, noise in [0, 10], sensor > 0")
      ->capture_default_str();
  command.add_option("--motor-fraction", s.controller.motor_fraction,
                     "Learned motor noise covariance as a fraction of the actual, in (0, 1000]")->capture_default_str();
  command.add_option("--sensor-fraction", s.controller.sensor_fraction,
                     "Learned sensor noise covariance as a fraction of the actual, in (0, 1000]")->capture_default_str();
  command.add_option("--damping", s.model.joints.damping, "Joint damping: literal (C = 2 zeta tau) or critical (C = 2 zeta I / tau)")
      ->transform(choices<core::DampingConvention>(
          {{"literal", core::DampingConvention::literal}, {"critical", core::DampingConvention::critical}}))
      ->capture_default_str();
  command.add_option("--hip-torque", s.model.hip_torque, "Hip torque form: internal or upper_body")
      ->transform(choices<core::HipTorqueForm>(
          {{"internal", core::HipTorqueForm::internal}, {"upper_body", core::HipTorqueForm::upper_body}}))
      ->capture_default_str();
  command.add_option("--slip-angle", s.model.slip_angle, "Slip angle: linear ([M]) or exact")
      ->transform(choices<core::SlipAngleForm>(
          {{"linear", core::SlipAngleForm::linear}, {"exact", core::SlipAngleForm::exact}}))
      ->capture_default_str();
  command.add_option("--kalman", s.controller.kalman_form, "Kalman gain form: predictor or current")
      ->transform(choices<core::KalmanForm>(
          {{"predictor", core::KalmanForm::predictor}, {"current", core::KalmanForm::current}}))
      ->capture_default_str();
  command.add_option("--noise-model", s.controller.noise_model, "Noise scaling: paper or white")
      ->transform(choices<core::NoiseModel>({{"paper", core::NoiseModel::paper}, {"white", core::NoiseModel::white}}))
      ->capture_default_str();
  command.add_option("--dt", s.trial.dt, "Simulation step dt [s]; the control interval is 2 dt, in (0, 0.1]")
      ->capture_default_str();
}

void add_delay_options(CLI::App& command, PointOptions& options) {
  core::ControllerSpec& c = options.spec.controller;
  command.add_option("--motor-delay", c.motor_delay,
                     "Motor delay d_m [s], in [0, 2], rounded to the nearest control interval 2 dt")
      ->capture_default_str();
  command.add_option("--sensory-delay", c.sensory_delay,
                     "Sensory delay d_s [s], in [0, 2], rounded to the nearest control interval 2 dt")
      ->capture_default_str();
  command.add_option("--compensation", c.delay_compensation,
                     "Delayed OFC: naive (delayed signals) or predictive (delay-compensating estimator)")
      ->transform(choices<core::DelayCompensation>(
          {{"naive", core::DelayCompensation::naive}, {"predictive", core::DelayCompensation::predictive}}))
      ->capture_default_str();
}

void add_trial_options(CLI::App& command, PointOptions& options) {
  add_delay_options(command, options);
  core::TrialSettings& t = options.spec.trial;
  command.add_option("--duration", t.duration, "Trial duration [s], in (0, 3600]")->capture_default_str();
  command.add_option("--integrator", t.integrator, "Plant integrator: dopri5 (adaptive) or rk4 (fixed step)")
      ->transform(choices<core::IntegratorKind>(
          {{"dopri5", core::IntegratorKind::dopri5}, {"rk4", core::IntegratorKind::rk4}}))
      ->capture_default_str();
  command.add_option("--substeps", t.rk4_substeps, "RK4 steps per control interval, in [1, 1000]")->capture_default_str();
  command.add_option("--rtol", t.relative_tolerance, "Dormand-Prince relative tolerance, in [1e-12, 0.1]")
      ->capture_default_str();
  command.add_option("--atol", t.absolute_tolerance, "Dormand-Prince absolute tolerance, in [1e-15, 0.1]")
      ->capture_default_str();
  command.add_option("--max-curvature", t.max_curvature, "Skid threshold on |curvature| [1/m], in (0, 100]")
      ->capture_default_str();
}

core::PointSpec resolve_point(const PointOptions& options) {
  core::PointSpec spec = options.spec;
  spec.controller.noise = core::NoiseAmplitudes::uniform(options.noise);
  const std::vector<core::FieldError> errors = core::validate(spec);
  if (!errors.empty()) {
    const core::FieldError& first = errors.front();
    throw UsageError(option_name(first.field) + ": " + first.message);
  }
  return spec;
}

}  // namespace bikeofc::cli
