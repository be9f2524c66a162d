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

namespace {

// The 13 rider values in PointOptions::rider_values order, with where each lives.
double& rider_value(core::PdRider& rider, std::size_t index) {
  core::PdRiderGains& k = rider.gains;
  core::PdRiderDelays& d = rider.delays;
  double* fields[] = {&k.kh0, &k.kh1, &k.kh2, &k.kh3, &k.kh4, &k.kb1, &k.kb2,
                      &k.kb3, &k.kb4, &d.tau1, &d.tau2, &d.tau3, &d.tau4};
  return *fields[index];
}

constexpr const char* kRiderValueNames[] = {"kh0", "kh1", "kh2", "kh3", "kh4", "kb1", "kb2",
                                            "kb3", "kb4", "tau1", "tau2", "tau3", "tau4"};
constexpr const char* kRiderValueHelp[] = {
    "[W] hip gain on phi_h(t) [N m/rad]", "[W] hip gain on phi_b(t - tau1) [N m/rad]",
    "[W] hip gain on phi_b'(t - tau2) [N m s/rad]", "[W] hip gain on phi_h(t - tau1) [N m/rad]",
    "[W] hip gain on phi_h'(t - tau2) [N m s/rad]", "[W] steering gain on phi_b(t - tau3) [m^2/s^2]",
    "[W] steering gain on phi_b'(t - tau4) [m^2/s]", "[W] steering gain on phi_h(t - tau3) [m^2/s^2]",
    "[W] steering gain on phi_h'(t - tau4) [m^2/s]", "[W] hip angle delay tau1 [s], in [0, 2]",
    "[W] hip rate delay tau2 [s], in [0, 2]", "[W] steering angle delay tau3 [s], in [0, 2]",
    "[W] steering rate delay tau4 [s], in [0, 2]"};

}  // namespace

void add_rider_options(CLI::App& command, PointOptions& options) {
  command.add_option("--controller", options.spec.controller.kind,
                     "Controller: ofc ([M]'s optimal feedback control) or pd_delay ([W]'s delayed PD rider, SDP only)")
      ->transform(choices<core::ControllerKind>(
          {{"ofc", core::ControllerKind::ofc}, {"pd_delay", core::ControllerKind::pd_delay}}))
      ->capture_default_str();
  std::map<std::string, core::RiderSubject> subjects;
  for (core::RiderSubject subject : core::rider_subjects) subjects[core::to_string(subject)] = subject;
  command.add_option("--subject", options.subject,
                     "pd_delay: [W]'s rider A..E, whose mean gains and delays (Tables I-II) are used")
      ->transform(CLI::CheckedTransformer(subjects))
      ->capture_default_str();
  for (std::size_t i = 0; i < options.rider_values.size(); ++i) {
    command.add_option(std::string("--") + kRiderValueNames[i], options.rider_values[i],
                       std::string(kRiderValueHelp[i]) + "; overrides --subject");
  }
}

void add_trial_options(CLI::App& command, PointOptions& options) {
  add_delay_options(command, options);
  add_rider_options(command, options);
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
  spec.controller.rider = core::wang_yi_liu_subject(options.subject);
  for (std::size_t i = 0; i < options.rider_values.size(); ++i) {
    if (options.rider_values[i]) rider_value(spec.controller.rider, i) = *options.rider_values[i];
  }
  const std::vector<core::FieldError> errors = core::validate(spec);
  if (!errors.empty()) {
    const core::FieldError& first = errors.front();
    throw UsageError(option_name(first.field) + ": " + first.message);
  }
  return spec;
}

}  // namespace bikeofc::cli
