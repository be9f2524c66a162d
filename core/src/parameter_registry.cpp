// The parameter registry (parameter_registry.hpp): each point parameter once.

#include "bikeofc/core/parameter_registry.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "bikeofc/core/check.hpp"
#include "enum_names.hpp"

namespace bikeofc::core {
namespace {

Range open_closed(double low, double high) { return {low, true, high, false}; }
Range closed(double low, double high) { return {low, false, high, false}; }

template <typename Enum>
Enum checked_choice(std::string_view name) {
  const std::optional<Enum> value = parse_enum<Enum>(name);
  BIKEOFC_CHECK(value.has_value(), "a choice setter was given \"" + std::string(name) +
                                       "\", which is none of its choices");
  return *value;
}

// An integer setter's value as an int. Its callers check the range first (spec, options, the
// Python module), as for a choice; a value that is no int (NaN, a fraction, beyond int) is their
// error, refused here rather than converted with undefined behaviour.
int checked_integer(double value) {
  BIKEOFC_CHECK(value >= std::numeric_limits<int>::min() &&
                    value <= std::numeric_limits<int>::max() && value == std::trunc(value),
                "an integer setter was given " + std::to_string(value) + ", which is no int");
  return static_cast<int>(value);
}

std::vector<std::string_view> subject_choices() {
  std::vector<std::string_view> choices = enum_names<RiderSubject>();
  choices.emplace_back("custom");  // keeps the rider values as they are
  return choices;
}

// The accessors of a field of PointSpec, as Parameter's members.
#define BIKEOFC_NUMBER(member)                                \
  .set_number = [](PointSpec& p, double v) { p.member = v; }, \
  .get_number = [](const PointSpec& p) { return static_cast<double>(p.member); }
#define BIKEOFC_INTEGER(member)                                                \
  .set_number = [](PointSpec& p, double v) { p.member = checked_integer(v); }, \
  .get_number = [](const PointSpec& p) { return static_cast<double>(p.member); }
#define BIKEOFC_CHOICE(member)                                                                \
  .set_choice = [](PointSpec& p,                                                              \
                   std::string_view s) { p.member = checked_choice<decltype(p.member)>(s); }, \
  .get_choice = [](const PointSpec& p) -> std::string_view { return to_string(p.member); }
// A BDP geometry number: the same help prefix and accessors for every one.
#define BIKEOFC_BDP(parameter_name, parameter_unit, parameter_range, text, member)            \
  {                                                                                           \
    .name = parameter_name, .type = ParameterType::number, .unit = parameter_unit,            \
    .range = parameter_range,                                                                 \
    .help = "BDP: " text " Default: tests/reference/bdp_parameters.json.", .sweepable = true, \
    BIKEOFC_NUMBER(model.bdp.member)                                                          \
  }

std::vector<Parameter> make_parameters() {
  return {
      // Top-level fields of an experiment: the plant and how its trials are integrated.
      {.name = "model",
       .type = ParameterType::choice,
       .choices = enum_names<ModelKind>(),
       .help = "The plant: \"sdp\" the steered double pendulum (MODEL.md section 1), \"bdp\" the "
               "benchmark double pendulum (section 2), \"bikebot\" [W]'s rider-bikebot "
               "(section 7; controller pd_delay, in trials and in linear stability).",
       .sweepable = false,
       BIKEOFC_CHOICE(model.kind)},
      {.name = "duration",
       .type = ParameterType::number,
       .unit = "s",
       .range = open_closed(0, 3600),
       .help = "Length of a trial [s]; at least one control interval 2 dt, and at most 10,000,000 "
               "control intervals.",
       .sweepable = false,
       BIKEOFC_NUMBER(trial.duration)},
      {.name = "dt",
       .type = ParameterType::number,
       .unit = "s",
       .range = open_closed(0, 0.1),
       .help = "Time step [s]; the control interval is h = 2 dt.",
       .sweepable = false,
       BIKEOFC_NUMBER(trial.dt)},
      {.name = "integrator",
       .type = ParameterType::choice,
       .choices = enum_names<IntegratorKind>(),
       .help = "Plant integrator: adaptive Dormand-Prince 5(4) (ode45) or fixed-step RK4.",
       .sweepable = false,
       BIKEOFC_CHOICE(trial.integrator)},
      {.name = "substeps",
       .type = ParameterType::integer,
       .range = closed(1, 1000),
       .help = "RK4 steps per control interval (integrator rk4).",
       .sweepable = false,
       BIKEOFC_INTEGER(trial.rk4_substeps)},
      {.name = "rtol",
       .type = ParameterType::number,
       .range = closed(1e-12, 0.1),
       .help = "Relative tolerance of dopri5.",
       .sweepable = false,
       BIKEOFC_NUMBER(trial.relative_tolerance)},
      {.name = "atol",
       .type = ParameterType::number,
       .range = closed(1e-15, 0.1),
       .help = "Absolute tolerance of dopri5.",
       .sweepable = false,
       BIKEOFC_NUMBER(trial.absolute_tolerance)},
      {.name = "random_numbers",
       .type = ParameterType::choice,
       .choices = enum_names<RandomNumbers>(),
       .help = "Where each trial's noise comes from: \"independent\" (every point draws its own, "
               "from the seed, the point and the trial) or \"common\" (trial k of every point "
               "draws the same noise, from the seed and the trial alone; also across experiments "
               "with the same seed, dt and duration), so that two points compare trial by trial "
               "with paired statistics (bikeofc compare).",
       .sweepable = false,
       BIKEOFC_CHOICE(trial.random_numbers)},
      // Point parameters: the model (MODEL.md sections 1, 2 and 6).
      {.name = "speed",
       .type = ParameterType::number,
       .unit = "m/s",
       .range = open_closed(0, 20),
       .help = "Forward speed v of the plant [m/s] (MODEL.md section 1).",
       .sweepable = true,
       BIKEOFC_NUMBER(model.speed)},
      {.name = "gravity",
       .type = ParameterType::number,
       .unit = "m/s^2",
       .range = open_closed(0, 100),
       .help = "Gravity g [m/s^2]; for the BDP also the benchmark's g.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.gravity)},
      {.name = "damping",
       .type = ParameterType::choice,
       .choices = enum_names<DampingConvention>(),
       .help = "Joint damping convention (MODEL.md section 6 item 1): \"literal\" C = 2 zeta tau "
               "as [M] prints it (reproduces [M]); \"critical\" C = 2 zeta I / tau. Reports must "
               "say which one they used.",
       .convention =
           "[M] Eq 7 prints C = 2 zeta tau; in Eq 2's units critical damping is 2 zeta I / "
           "tau. \"literal\" (the default) leaves both joints far below critical damping and "
           "reproduces [M]'s skid percentages; with \"critical\" the SDP almost never skids "
           "in any of [M]'s three studies. MODEL.md section 6 item 1, REPRODUCTION.md.",
       .sweepable = true,
       BIKEOFC_CHOICE(model.joints.damping)},
      {.name = "damping_ratio",
       .type = ParameterType::number,
       .range = closed(0, 10),
       .help = "Damping ratio zeta of both actuated joints.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.joints.damping_ratio)},
      {.name = "time_constant",
       .type = ParameterType::number,
       .unit = "s",
       .range = open_closed(0, 10),
       .help = "Time constant tau [s] of both actuated joints; stiffness K = I / tau^2.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.joints.time_constant)},
      {.name = "hip_torque",
       .type = ParameterType::choice,
       .choices = enum_names<HipTorqueForm>(),
       .help = "How the hip torque enters (MODEL.md section 1): \"internal\" [-T, T] on the two "
               "bodies, or \"upper_body\" [0, T] as [M] Eq 3 prints it.",
       .convention =
           "[M]'s text describes hip torques that act between the two bodies ([-T, T]); its "
           "Eq 3 prints [0, T]. \"internal\" (the default) matches [M]'s numbers better. "
           "MODEL.md section 6 item 2.",
       .sweepable = true,
       BIKEOFC_CHOICE(model.hip_torque)},
      {.name = "slip_angle",
       .type = ParameterType::choice,
       .choices = enum_names<SlipAngleForm>(),
       .help = "Slip angle beta(delta): \"linear\" w_r delta / W ([M]) or \"exact\" atan(w_r "
               "tan(delta) / W).",
       .convention =
           "[M]'s linear slip angle or the exact kinematic one; they differ by under 0.4% "
           "for steering angles below 20 degrees. MODEL.md section 6 item 7.",
       .sweepable = true,
       BIKEOFC_CHOICE(model.slip_angle)},
      {.name = "noise",
       .type = ParameterType::number,
       .range = open_closed(0, 10),
       .help = "One noise amplitude c for all three: sets noise_steer, noise_hip and noise_sensor "
               "(the study default). A noise_* given anywhere (parameters or sweep) overrides it. "
               "Must be > 0 since noise_sensor must be; to switch the motor noise off, set "
               "noise_steer and noise_hip to 0.",
       .sweepable = true,
       .shorthand = true,
       .set_number = [](PointSpec& p,
                        double v) { p.controller.noise = NoiseAmplitudes::uniform(v); },
       .get_number =
           [](const PointSpec& p) {
             const NoiseAmplitudes& n = p.controller.noise;
             return n.steer == n.hip && n.hip == n.sensor
                        ? n.steer
                        : std::numeric_limits<double>::quiet_NaN();
           }},
      {.name = "noise_steer",
       .type = ParameterType::number,
       .range = closed(0, 10),
       .help =
           "Motor noise amplitude c_delta of the steering torque (Phi = diag(c_delta, c_phi2)).",
       .sweepable = true,
       BIKEOFC_NUMBER(controller.noise.steer)},
      {.name = "noise_hip",
       .type = ParameterType::number,
       .range = closed(0, 10),
       .help = "Motor noise amplitude c_phi2 of the hip torque.",
       .sweepable = true,
       BIKEOFC_NUMBER(controller.noise.hip)},
      {.name = "noise_sensor",
       .type = ParameterType::number,
       .range = open_closed(0, 10),
       .help = "Sensor noise amplitude c_y (Xi = c_y I6); must be > 0 (the Kalman DARE needs a "
               "positive definite sensor covariance).",
       .sweepable = true,
       BIKEOFC_NUMBER(controller.noise.sensor)},
      {.name = "motor_fraction",
       .type = ParameterType::number,
       .range = open_closed(0, 1000),
       .help = "f of the learned motor noise covariance Sigma_h (MODEL.md section 3).",
       .sweepable = true,
       .controller_only = ControllerKind::ofc,
       BIKEOFC_NUMBER(controller.ofc().motor_fraction)},
      {.name = "sensor_fraction",
       .type = ParameterType::number,
       .range = open_closed(0, 1000),
       .help = "f of the learned sensor noise covariance Psi_h (MODEL.md section 3).",
       .sweepable = true,
       .controller_only = ControllerKind::ofc,
       BIKEOFC_NUMBER(controller.ofc().sensor_fraction)},
      {.name = "speed_fraction",
       .type = ParameterType::number,
       .range = open_closed(0, 10),
       .help = "Speed of the controller's internal model as a fraction of the plant speed: v_model "
               "= speed_fraction * v ([M] study 3).",
       .sweepable = true,
       BIKEOFC_NUMBER(controller.speed_fraction)},
      {.name = "kalman",
       .type = ParameterType::choice,
       .choices = enum_names<KalmanForm>(),
       .help = "Kalman gain form (MODEL.md section 6 item 3): \"predictor\" L in [M]'s printed "
               "update, \"current\" K in the filter form.",
       .convention =
           "[M] prints the predictor update xhat = A_h xhat + B_h u_prev + L (y - xhat); "
           "\"current\" is the filter form. It changes the undelayed loop's spectrum a little "
           "and the linear delay edge of the printed-update predictive OFC a lot (first "
           "unstable at 0.14 s in the predictor form, at 0.18 s (SDP) and 0.32 s (BDP) in the "
           "current form). MODEL.md section 6 item 3, DELAYS.md section 2a.",
       .sweepable = true,
       .controller_only = ControllerKind::ofc,
       BIKEOFC_CHOICE(controller.ofc().kalman_form)},
      {.name = "noise_model",
       .type = ParameterType::choice,
       .choices = enum_names<NoiseModel>(),
       .help = "Noise scaling (MODEL.md section 6 item 4): \"paper\" as [M] writes it, \"white\" "
               "the discrete equivalent of continuous white noise.",
       .convention =
           "How [M]'s discrete noise scales with the control interval h: \"paper\" (the "
           "default) as printed, under which the learned covariance with motor_fraction 1 "
           "overstates the disturbance the held noise causes (the consistent filter lies "
           "near motor_fraction = h^2); \"white\" the sampled continuous white noise, "
           "consistent at 1. It decides the direction of study 2's learned-noise asymmetry. "
           "MODEL.md section 6 item 4, REPRODUCTION.md.",
       .sweepable = true,
       BIKEOFC_CHOICE(controller.noise_model)},
      {.name = "motor_delay",
       .type = ParameterType::number,
       .unit = "s",
       .range = closed(0, 2),
       .help = "Motor delay d_m [s] (MODEL.md section 5): the plant receives the command issued "
               "d_m earlier. Rounded to the nearest whole control interval h = 2 dt (halves away "
               "from zero); at most 100 intervals.",
       .sweepable = true,
       .controller_only = ControllerKind::ofc,
       BIKEOFC_NUMBER(controller.ofc().motor_delay)},
      {.name = "sensory_delay",
       .type = ParameterType::number,
       .unit = "s",
       .range = closed(0, 2),
       .help = "Sensory delay d_s [s] (MODEL.md section 5): the estimator receives the sensory "
               "input from d_s earlier. Rounded to the nearest whole control interval h = 2 dt "
               "(halves away from zero); at most 100 intervals.",
       .sweepable = true,
       .controller_only = ControllerKind::ofc,
       BIKEOFC_NUMBER(controller.ofc().sensory_delay)},
      {.name = "delay_compensation",
       .type = ParameterType::choice,
       .choices = enum_names<DelayCompensation>(),
       .help =
           "How the controller treats delays (MODEL.md section 5): \"naive\" feeds [M]'s loop the "
           "delayed signals; \"predictive\" estimates the delayed state and predicts it forward "
           "over d_s + d_m with the commands still in flight (docs/DELAYS-DERIVATION.md); "
           "\"predictive_printed\" predicts alike but keeps [M]'s printed estimator update, "
           "fed the controller's own previous command (DELAYS-DERIVATION section 4a); "
           "\"predictive_from_measurement\" keeps [M]'s update under the plant timing of "
           "[M]'s Fig 4: fed the command the plant received over the interval ending at the "
           "measurement, its estimate (of the state at t - d_s) predicted over d_s + d_m "
           "(section 4b).",
       .convention =
           "[M] has no delays; how its estimator is extended to them. All three predictive "
           "readings run xhat = A_h xhat + B_h u_{k-a} + L (y_{k-n_s} - xhat) and predict over "
           "H intervals (T = total delay in intervals): \"predictive\" (a = T, H = T - 1: the "
           "timing of [M]'s Eqs 8-9, the textbook one-step predictor; linearly stable at "
           "every delay with an exact internal model), \"predictive_printed\" (a = 1, "
           "H = T - 1: u_prev read as the controller's last command; unstable from 0.14 s) or "
           "\"predictive_from_measurement\" (a = T + 1, H = T: the plant timing of [M]'s "
           "Fig 4 with [M]'s innovation; unstable from 0.20 s (SDP) and 0.22 s (BDP)); "
           "\"naive\" is the loop fed the delayed signals. It decides every delay edge. "
           "MODEL.md section 5, DELAYS-DERIVATION.md sections 4-4c, DELAYS.md section 2a.",
       .sweepable = true,
       .controller_only = ControllerKind::ofc,
       BIKEOFC_CHOICE(controller.ofc().delay_compensation)},
      {.name = "controller",
       .type = ParameterType::choice,
       .choices = enum_names<ControllerKind>(),
       .help = "What balances the bicycle (MODEL.md sections 3-5): \"ofc\", [M]'s stochastic "
               "optimal feedback control (models sdp and bdp), or \"pd_delay\", [W]'s delayed PD "
               "rider (steering angle imposed; models sdp and bikebot). The parameters of the "
               "other controller do not apply "
               "and are refused.",
       .sweepable = true,
       .set_choice =
           [](PointSpec& p, std::string_view s) {
             p.controller.set_kind(checked_choice<ControllerKind>(s));
           },
       .get_choice = [](const PointSpec& p) -> std::string_view {
         return to_string(p.controller.kind());
       }},
      // [W]'s PD rider (MODEL.md section 5).
      {.name = "subject",
       .type = ParameterType::choice,
       .choices = subject_choices(),
       .help = "pd_delay: [W]'s rider A..E, whose mean identified gains and delays ([W] Tables "
               "I-II) set kh0..kh4, kb1..kb4 and tau1..tau4; any of those given explicitly "
               "overrides it. [W] Fig 11's sets: \"mean\" (the five riders' mean gains and "
               "delays), \"mean-sd\" and \"mean+sd\" (the gains one pooled standard deviation "
               "below and above, delays at the mean; MODEL.md section 5). \"custom\" changes "
               "nothing.",
       .sweepable = true,
       .shorthand = true,
       .controller_only = ControllerKind::pd_delay,
       .set_choice =
           [](PointSpec& p, std::string_view s) {
             if (const auto subject = parse_enum<RiderSubject>(s))
               p.controller.pd_rider().rider = wang_yi_liu_subject(*subject);
           },
       .get_choice = [](const PointSpec& p) -> std::string_view {
         const auto subject = matching_subject(p.controller.pd_rider().rider);
         return subject ? to_string(*subject) : "custom";
       }},
      {.name = "kh0",
       .type = ParameterType::number,
       .unit = "N m/rad",
       .range = closed(-1e4, 1e4),
       .help = "pd_delay: [W]'s gain in the hip torque u_h [N m/rad, on phi_h(t)]; phi_b = phi1, "
               "phi_h = phi2 - phi1. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.gains.kh0)},
      {.name = "kh1",
       .type = ParameterType::number,
       .unit = "N m/rad",
       .range = closed(-1e4, 1e4),
       .help = "pd_delay: [W]'s gain in the hip torque u_h [N m/rad, on phi_b(t - tau1)]; phi_b = "
               "phi1, phi_h = phi2 - phi1. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.gains.kh1)},
      {.name = "kh2",
       .type = ParameterType::number,
       .unit = "N m s/rad",
       .range = closed(-1e4, 1e4),
       .help = "pd_delay: [W]'s gain in the hip torque u_h [N m s/rad, on phi_b'(t - tau2)]; phi_b "
               "= phi1, phi_h = phi2 - phi1. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.gains.kh2)},
      {.name = "kh3",
       .type = ParameterType::number,
       .unit = "N m/rad",
       .range = closed(-1e4, 1e4),
       .help = "pd_delay: [W]'s gain in the hip torque u_h [N m/rad, on phi_h(t - tau1)]; phi_b = "
               "phi1, phi_h = phi2 - phi1. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.gains.kh3)},
      {.name = "kh4",
       .type = ParameterType::number,
       .unit = "N m s/rad",
       .range = closed(-1e4, 1e4),
       .help = "pd_delay: [W]'s gain in the hip torque u_h [N m s/rad, on phi_h'(t - tau2)]; phi_b "
               "= phi1, phi_h = phi2 - phi1. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.gains.kh4)},
      {.name = "kb1",
       .type = ParameterType::number,
       .unit = "m^2/s^2",
       .range = closed(-1e4, 1e4),
       .help = "pd_delay: [W]'s gain in the steering angle delta = (1/v^2) (...) [m^2/s^2, on "
               "phi_b(t - tau3)]; phi_b = phi1, phi_h = phi2 - phi1. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.gains.kb1)},
      {.name = "kb2",
       .type = ParameterType::number,
       .unit = "m^2/s",
       .range = closed(-1e4, 1e4),
       .help = "pd_delay: [W]'s gain in the steering angle delta = (1/v^2) (...) [m^2/s, on "
               "phi_b'(t - tau4)]; phi_b = phi1, phi_h = phi2 - phi1. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.gains.kb2)},
      {.name = "kb3",
       .type = ParameterType::number,
       .unit = "m^2/s^2",
       .range = closed(-1e4, 1e4),
       .help = "pd_delay: [W]'s gain in the steering angle delta = (1/v^2) (...) [m^2/s^2, on "
               "phi_h(t - tau3)]; phi_b = phi1, phi_h = phi2 - phi1. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.gains.kb3)},
      {.name = "kb4",
       .type = ParameterType::number,
       .unit = "m^2/s",
       .range = closed(-1e4, 1e4),
       .help = "pd_delay: [W]'s gain in the steering angle delta = (1/v^2) (...) [m^2/s, on "
               "phi_h'(t - tau4)]; phi_b = phi1, phi_h = phi2 - phi1. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.gains.kb4)},
      {.name = "tau1",
       .type = ParameterType::number,
       .unit = "s",
       .range = closed(0, 2),
       .help = "pd_delay: [W]'s delay of the hip angle feedback [s], rounded to whole control "
               "intervals in trials and in the sampled stability analysis, used as given in the "
               "continuous one; at most 100 intervals. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.delays.tau1)},
      {.name = "tau2",
       .type = ParameterType::number,
       .unit = "s",
       .range = closed(0, 2),
       .help = "pd_delay: [W]'s delay of the hip rate feedback [s], rounded to whole control "
               "intervals in trials and in the sampled stability analysis, used as given in the "
               "continuous one; at most 100 intervals. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.delays.tau2)},
      {.name = "tau3",
       .type = ParameterType::number,
       .unit = "s",
       .range = closed(0, 2),
       .help = "pd_delay: [W]'s delay of the steering angle feedback [s], rounded to whole control "
               "intervals in trials and in the sampled stability analysis, used as given in the "
               "continuous one; at most 100 intervals. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.delays.tau3)},
      {.name = "tau4",
       .type = ParameterType::number,
       .unit = "s",
       .range = closed(0, 2),
       .help = "pd_delay: [W]'s delay of the steering rate feedback [s], rounded to whole control "
               "intervals in trials and in the sampled stability analysis, used as given in the "
               "continuous one; at most 100 intervals. Default: subject A's.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().rider.delays.tau4)},
      // The OFC cost (MODEL.md section 3).
      {.name = "cost_steer",
       .type = ParameterType::number,
       .range = closed(0, 1e6),
       .help = "Cost weight w_delta of the steering angle in Q.",
       .sweepable = true,
       .controller_only = ControllerKind::ofc,
       BIKEOFC_NUMBER(controller.ofc().cost.steer)},
      {.name = "cost_upper_body",
       .type = ParameterType::number,
       .range = closed(0, 1e6),
       .help = "Cost weight w_phi2 of the upper-body lean angle in Q.",
       .sweepable = true,
       .controller_only = ControllerKind::ofc,
       BIKEOFC_NUMBER(controller.ofc().cost.upper_body)},
      {.name = "effort_steer",
       .type = ParameterType::number,
       .range = open_closed(0, 1e6),
       .help = "Effort weight of the steering torque (R = diag(effort_steer, effort_hip)).",
       .sweepable = true,
       .controller_only = ControllerKind::ofc,
       BIKEOFC_NUMBER(controller.ofc().cost.effort_steer)},
      {.name = "effort_hip",
       .type = ParameterType::number,
       .range = open_closed(0, 1e6),
       .help = "Effort weight of the hip torque.",
       .sweepable = true,
       .controller_only = ControllerKind::ofc,
       BIKEOFC_NUMBER(controller.ofc().cost.effort_hip)},
      // The trial (MODEL.md sections 4 and 6 item 5).
      {.name = "max_curvature",
       .type = ParameterType::number,
       .unit = "1/m",
       .range = open_closed(0, 100),
       .help = "Skid threshold: a trial skids when |kappa| exceeds it [1/m] ([M]: 0.3969).",
       .sweepable = true,
       BIKEOFC_NUMBER(trial.max_curvature)},
      {.name = "max_steer_angle",
       .type = ParameterType::number,
       .unit = "rad",
       .range = open_closed(0, 1.5707963267948966),
       .help = "A trial has failed (and counts as a skid) when |delta| exceeds it [rad] (MODEL.md "
               "section 6 item 5).",
       .sweepable = true,
       BIKEOFC_NUMBER(trial.max_steer_angle)},
      {.name = "initial_lean",
       .type = ParameterType::number,
       .unit = "rad",
       .range = closed(-0.5, 0.5),
       .help = "Lean angle phi1 at t = 0 [rad]; the rest of the state starts at 0, and the delay "
               "lines hold the "
               "noise-free measurement of this initial state. For stability tests started off "
               "upright; [M]'s "
               "trials start upright (0).",
       .sweepable = true,
       BIKEOFC_NUMBER(trial.initial_lean)},
      // [W]'s rider-bikebot (MODEL.md section 7): every point has these values (the
      // points table's last columns); only a bikebot point uses them.
      {.name = "bikebot_wheelbase",
       .type = ParameterType::number,
       .unit = "m",
       .range = open_closed(0, 10),
       .help = "Bikebot: wheelbase l [m] ([W] (1)-(3)). Default: [MP]'s.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.wheelbase)},
      {.name = "bikebot_trail",
       .type = ParameterType::number,
       .unit = "m",
       .range = closed(-1, 1),
       .help =
           "Bikebot: trail l_t [m] of the gravitational steering torque, [W] (3). Default: [MP]'s.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.trail)},
      {.name = "bikebot_caster",
       .type = ParameterType::number,
       .unit = "rad",
       .range = closed(-1.5, 1.5),
       .help = "Bikebot: caster angle epsilon [rad], the steering axis from the vertical ([W] "
               "(1)-(3)). Default: [MP]'s steer axis tilt pi/10.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.caster)},
      {.name = "bikebot_mass",
       .type = ParameterType::number,
       .unit = "kg",
       .range = open_closed(0, 1000),
       .help = "Bikebot: mass m_b [kg] of the bicycle with the rider's legs (MODEL.md section 7).",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.mass)},
      {.name = "bikebot_cog_height",
       .type = ParameterType::number,
       .unit = "m",
       .range = open_closed(0, 10),
       .help = "Bikebot: height h_b [m] of its CoG G above the ground, upright.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.cog_height)},
      {.name = "bikebot_cog_forward",
       .type = ParameterType::number,
       .unit = "m",
       .range = closed(-10, 10),
       .help = "Bikebot: position l_b [m] of its CoG G along the wheelbase, from the rear contact.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.cog_forward)},
      {.name = "bikebot_roll_inertia",
       .type = ParameterType::number,
       .unit = "kg m^2",
       .range = closed(0, 1000),
       .help =
           "Bikebot: roll inertia J_b [kg m^2] of the bikebot about its CoG, along the wheelbase.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.roll_inertia)},
      {.name = "bikebot_seat_height",
       .type = ParameterType::number,
       .unit = "m",
       .range = open_closed(0, 10),
       .help =
           "Bikebot: height h_s [m] of the seat S, the upper body's roll axis, above the ground.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.seat_height)},
      {.name = "bikebot_seat_forward",
       .type = ParameterType::number,
       .unit = "m",
       .range = closed(-10, 10),
       .help = "Bikebot: position l_s [m] of the seat along the wheelbase, from the rear contact.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.seat_forward)},
      {.name = "bikebot_upper_mass",
       .type = ParameterType::number,
       .unit = "kg",
       .range = open_closed(0, 1000),
       .help = "Bikebot: mass m_h [kg] of the rider's upper body (head, arms and trunk).",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.upper_mass)},
      {.name = "bikebot_upper_cog",
       .type = ParameterType::number,
       .unit = "m",
       .range = open_closed(0, 10),
       .help = "Bikebot: distance h_h [m] of the upper body's CoG above the seat.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.upper_cog)},
      {.name = "bikebot_upper_inertia",
       .type = ParameterType::number,
       .unit = "kg m^2",
       .range = closed(0, 1000),
       .help = "Bikebot: roll inertia J_h [kg m^2] of the upper body about its CoG.",
       .sweepable = true,
       BIKEOFC_NUMBER(model.bikebot.upper_inertia)},
      // The BDP's bicycle ([MP]'s 25 design parameters but g; defaults
      // tests/reference/bdp_parameters.json)
      // and upper body (MODEL.md section 2).
      BIKEOFC_BDP("bdp_wheelbase", "m", open_closed(0, 10), "wheelbase w [m], [MP] Table 1.",
                  bicycle.w),
      BIKEOFC_BDP("bdp_trail", "m", closed(-1, 1), "trail c [m].", bicycle.c),
      BIKEOFC_BDP("bdp_steer_tilt", "rad", closed(-1.5, 1.5),
                  "steer axis tilt lambda from the vertical [rad].", bicycle.lambda),
      BIKEOFC_BDP("bdp_rear_wheel_radius", "m", open_closed(0, 10), "rear wheel radius r_R [m].",
                  bicycle.rR),
      BIKEOFC_BDP("bdp_rear_wheel_mass", "kg", open_closed(0, 1000), "rear wheel mass m_R [kg].",
                  bicycle.mR),
      BIKEOFC_BDP("bdp_rear_wheel_ixx", "kg m^2", closed(0, 1000),
                  "rear wheel inertia I_Rxx [kg m^2] about a diameter.", bicycle.IRxx),
      BIKEOFC_BDP("bdp_rear_wheel_iyy", "kg m^2", closed(0, 1000),
                  "rear wheel spin inertia I_Ryy [kg m^2].", bicycle.IRyy),
      BIKEOFC_BDP(
          "bdp_rear_frame_x", "m", closed(-10, 10),
          "rear frame (with the rider's lower body) CoG x_B [m], forward of the rear contact.",
          bicycle.xB),
      BIKEOFC_BDP("bdp_rear_frame_z", "m", closed(-10, 10),
                  "rear frame CoG z_B [m] (z points down: negative above the ground).", bicycle.zB),
      BIKEOFC_BDP("bdp_rear_frame_mass", "kg", open_closed(0, 1000),
                  "rear frame mass m_B [kg] (bicycle frame and the rider's lower body).",
                  bicycle.mB),
      BIKEOFC_BDP("bdp_rear_frame_ixx", "kg m^2", closed(0, 1000),
                  "rear frame inertia I_Bxx [kg m^2] about its CoG.", bicycle.IBxx),
      BIKEOFC_BDP("bdp_rear_frame_iyy", "kg m^2", closed(0, 1000),
                  "rear frame inertia I_Byy [kg m^2].", bicycle.IByy),
      BIKEOFC_BDP("bdp_rear_frame_izz", "kg m^2", closed(0, 1000),
                  "rear frame inertia I_Bzz [kg m^2].", bicycle.IBzz),
      BIKEOFC_BDP("bdp_rear_frame_ixz", "kg m^2", closed(-1000, 1000),
                  "rear frame product of inertia I_Bxz [kg m^2].", bicycle.IBxz),
      BIKEOFC_BDP("bdp_front_frame_x", "m", closed(-10, 10),
                  "front frame (handlebar, fork and the rider's arms) CoG x_H [m].", bicycle.xH),
      BIKEOFC_BDP("bdp_front_frame_z", "m", closed(-10, 10),
                  "front frame CoG z_H [m] (negative above the ground).", bicycle.zH),
      BIKEOFC_BDP("bdp_front_frame_mass", "kg", open_closed(0, 1000), "front frame mass m_H [kg].",
                  bicycle.mH),
      BIKEOFC_BDP("bdp_front_frame_ixx", "kg m^2", closed(0, 1000),
                  "front frame inertia I_Hxx [kg m^2] about its CoG.", bicycle.IHxx),
      BIKEOFC_BDP("bdp_front_frame_iyy", "kg m^2", closed(0, 1000),
                  "front frame inertia I_Hyy [kg m^2].", bicycle.IHyy),
      BIKEOFC_BDP("bdp_front_frame_izz", "kg m^2", closed(0, 1000),
                  "front frame inertia I_Hzz [kg m^2].", bicycle.IHzz),
      BIKEOFC_BDP("bdp_front_frame_ixz", "kg m^2", closed(-1000, 1000),
                  "front frame product of inertia I_Hxz [kg m^2].", bicycle.IHxz),
      BIKEOFC_BDP("bdp_front_wheel_radius", "m", open_closed(0, 10), "front wheel radius r_F [m].",
                  bicycle.rF),
      BIKEOFC_BDP("bdp_front_wheel_mass", "kg", open_closed(0, 1000), "front wheel mass m_F [kg].",
                  bicycle.mF),
      BIKEOFC_BDP("bdp_front_wheel_ixx", "kg m^2", closed(0, 1000),
                  "front wheel inertia I_Fxx [kg m^2] about a diameter.", bicycle.IFxx),
      BIKEOFC_BDP("bdp_front_wheel_iyy", "kg m^2", closed(0, 1000),
                  "front wheel spin inertia I_Fyy [kg m^2].", bicycle.IFyy),
      BIKEOFC_BDP("bdp_upper_mass", "kg", open_closed(0, 1000),
                  "mass m2 [kg] of the rider's upper body.", upper_mass),
      BIKEOFC_BDP("bdp_hip_height", "m", open_closed(0, 10),
                  "height L1 [m] of the hip joint above the ground.", lower_length),
      BIKEOFC_BDP("bdp_upper_length", "m", open_closed(0, 10),
                  "length L2 [m] of the upper body (CoG at L2/2, I2 = m2 L2^2 / 12).",
                  upper_length),
      BIKEOFC_BDP("bdp_rear_contact_to_cog", "m", closed(0, 10),
                  "distance w_r [m] from the rear contact to the combined CoG along the wheelbase, "
                  "for the slip angle in the curvature.",
                  rear_contact_to_cog),
      // Added last, so that the points table of an older file keeps its column order.
      {.name = "steering_actuation_delay",
       .type = ParameterType::number,
       .unit = "s",
       .range = closed(0, 2),
       .help = "pd_delay: [W]'s added steering actuation delay tau_s [s] (the steering follows "
               "the rider's command tau_s late; [W] Section IV, Fig 10): added to tau3 and tau4 "
               "in trials and in both stability analyses, the rider's own tau3, tau4 and "
               "subject unchanged. Default 0.",
       .sweepable = true,
       .controller_only = ControllerKind::pd_delay,
       BIKEOFC_NUMBER(controller.pd_rider().steering_actuation_delay)},
  };
}

#undef BIKEOFC_NUMBER
#undef BIKEOFC_INTEGER
#undef BIKEOFC_CHOICE
#undef BIKEOFC_BDP

// Integral bounds as integers (1000000, not 1e+06); others the shortest exact decimal.
std::string shortest(double value) {
  if (value == std::floor(value) && std::fabs(value) < 1e15)
    return std::to_string(static_cast<long long>(value));
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

}  // namespace

bool Range::contains(double value) const {
  if (!std::isfinite(value)) return false;
  const bool low_ok = low_open ? value > low : value >= low;
  const bool high_ok = high_open ? value < high : value <= high;
  return low_ok && high_ok;
}

std::string Range::describe() const {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string.
  std::string text;
  if (std::isinf(high)) {
    text.append(low_open ? "> " : ">= ").append(shortest(low));
    return text;
  }
  text.append(low_open ? "(" : "[").append(shortest(low)).append(", ").append(shortest(high));
  return text.append(high_open ? ")" : "]");
}

PointSpec Parameter::default_point() const {
  PointSpec point;
  if (controller_only) point.controller.set_kind(*controller_only);
  return point;
}

std::string Parameter::not_applicable_message(std::string_view other_controller,
                                              std::string_view whose) const {
  std::string text(name);
  text.append(": applies to controller \"").append(to_string(*controller_only));
  text.append("\" only, and ").append(whose).append(" \"");
  return text.append(other_controller).append("\"");
}

std::string Parameter::not_applicable_message(const PointSpec& point) const {
  return not_applicable_message(to_string(point.controller.kind()), "this point's controller is");
}

const std::vector<Parameter>& parameters() {
  static const std::vector<Parameter> table = make_parameters();
  return table;
}

std::vector<const Parameter*> conventions() {
  std::vector<const Parameter*> out;
  for (const Parameter& parameter : parameters())
    if (!parameter.convention.empty()) out.push_back(&parameter);
  return out;
}

const Parameter* find_parameter(std::string_view name) {
  for (const Parameter& parameter : parameters()) {
    if (parameter.name == name) return &parameter;
  }
  return nullptr;
}

}  // namespace bikeofc::core
