// The closed-loop trial of [M] Fig 4 (MODEL.md section 4).

#include "bikeofc/core/trial.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "bikeofc/core/delay_line.hpp"
#include "bikeofc/core/integrators.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "bikeofc/core/plant.hpp"
#include "bikeofc/core/random_stream.hpp"

namespace bikeofc::core {
namespace {

// Per-interval noise standard deviations, MODEL.md section 6 item 4.
struct NoiseScales {
  double steer, hip, sensor;
};

NoiseScales noise_scales(const ControllerSpec& controller, double h) {
  const NoiseAmplitudes& c = controller.noise;
  if (controller.noise_model == NoiseModel::paper) {
    return {std::sqrt(h * c.steer), std::sqrt(h * c.hip), std::sqrt(h * c.sensor)};
  }
  return {std::sqrt(c.steer / h), std::sqrt(c.hip / h), std::sqrt(c.sensor / h)};
}

struct NoTrace {
  void record(double, const State&, const State&, const Input&, double, double) {}
};

struct VectorTrace {
  std::vector<TraceSample>& samples;
  void record(double t, const State& x, const State& xhat, const Input& z, double kappa,
              double lean) {
    samples.push_back({t, x, xhat, z, kappa, lean});
  }
};

// The per-trial results of MODEL.md section 4, accumulated over the samples after each
// interval (section 6 item 6), and the end of a trial by skid or fall (item 5).
class TrialOutcomeRecorder {
 public:
  explicit TrialOutcomeRecorder(const TrialSettings& settings) : settings_(settings) {}

  /// Records the state after interval k (time t); true when the trial ends there.
  bool end_of_interval(int k, double t, const State& x, double kappa, double lean) {
    result_.intervals = k + 1;
    const bool finite = x.allFinite() && std::isfinite(kappa) && std::isfinite(lean);
    const bool fell = !finite || std::abs(x(1)) > std::numbers::pi / 2 ||
                      std::abs(x(0)) > settings_.max_steer_angle;
    if (finite) {
      sum_lean2_ += lean * lean;
      sum_steer2_ += x(0) * x(0);
      sum_upper2_ += x(2) * x(2);
      result_.max_curvature = std::max(result_.max_curvature, std::abs(kappa));
      result_.max_steer_rate = std::max(result_.max_steer_rate, std::abs(x(3)));
    }
    if (fell || std::abs(kappa) > settings_.max_curvature) {
      result_.skid = true;
      result_.fell = fell;
      result_.skid_time = t;
      return true;
    }
    return false;
  }

  TrialResult finish() {
    const double samples = std::max(1, result_.intervals);
    result_.rms_cog_lean = std::sqrt(sum_lean2_ / samples);
    result_.rms_steer = std::sqrt(sum_steer2_ / samples);
    result_.rms_upper_lean = std::sqrt(sum_upper2_ / samples);
    return result_;
  }

 private:
  const TrialSettings& settings_;
  TrialResult result_;
  double sum_lean2_ = 0.0, sum_steer2_ = 0.0, sum_upper2_ = 0.0;
};

template <typename Plant, typename Integrator, typename Trace>
TrialResult simulate(const PreparedPoint& point, const Plant& plant, Integrator integrator,
                     const TrialKey& key, Trace& trace) {
  const TrialSettings& settings = point.spec.trial;
  const LqgDesign& d = point.design;
  const double h = settings.control_interval();
  const int intervals = static_cast<int>(std::llround(settings.duration / h));
  const NoiseScales noise = noise_scales(point.spec.controller, h);
  const bool predictor = point.spec.controller.kalman_form == KalmanForm::predictor;
  NormalStream random(key);

  // MODEL.md section 5: delays in whole control intervals. A zero delay passes values through
  // as plain copies, so the undelayed loop of section 4 is reproduced bit for bit
  // (tests/core/trial_golden_test.cpp).
  const ControllerSpec& controller = point.spec.controller;
  const int motor_delay = delay_intervals(controller.motor_delay, h);
  const int sensory_delay = delay_intervals(controller.sensory_delay, h);
  const bool predictive = controller.delay_compensation == DelayCompensation::predictive;

  State x = State::Zero();
  x(1) = settings.initial_lean;
  State xhat = State::Zero();
  Input u_prev = Input::Zero();
  // Measurements on their way to the estimator; before t = 0 the sensors report the
  // (noise-free) initial state.
  DelayLine<State, max_delay_intervals> sensed(sensory_delay, x);
  // Efference copies of the issued commands u_{k-1}, ..., u_{k-d_s-d_m-1}: the plant receives
  // u_{k-d_m}; the predictive estimator needs all of them. No command before t = 0.
  DelayLine<Input, 2 * max_delay_intervals + 1> issued(sensory_delay + motor_delay + 1,
                                                       Input::Zero());
  TrialOutcomeRecorder outcome(settings);
  trace.record(0.0, x, xhat, Input::Zero(), 0.0, 0.0);
  typename Plant::Cache cache = plant.cache(x);

  for (int k = 0; k < intervals; ++k) {
    // Sensory input at t: y = C x + sqrt(h Xi) n2, C = I; the estimator gets the one from d_s
    // earlier.
    State y_now;
    for (int i = 0; i < 6; ++i) y_now(i) = x(i) + noise.sensor * random.next_normal();
    const State y = sensed.step(y_now);
    // The input the internal model applies in the update (docs/DELAYS-DERIVATION.md):
    // naive OFC uses the controller's own previous command, [M]'s u_prev. Predictive OFC uses
    // the command the plant actually received over the interval the update steps across:
    // u_{k-d_s-d_m} in the predictor form (whose xhat is the one-step prediction of x at
    // t - d_s + h) and u_{k-d_s-d_m-1} in the current form (xhat estimates x at t - d_s).
    // With no delay the predictor form would need u_k itself, not yet computed, and
    // predictive OFC is [M]'s loop unchanged.
    const int total_delay = sensory_delay + motor_delay;
    const int horizon = !predictive || total_delay == 0 ? 0
                        : predictor                     ? total_delay - 1
                                                        : total_delay;
    const Input& model_input = predictive && total_delay > 0 ? issued.ago(horizon + 1) : u_prev;
    if (predictor) {
      // As [M] prints the update: xhat <- Ah xhat + Bh u_prev + L (y - C xhat).
      xhat = d.Ah * xhat + d.Bh * model_input + d.kalman_gain * (y - xhat);
    } else {
      const State predicted = d.Ah * xhat + d.Bh * model_input;
      xhat = predicted + d.kalman_gain * (y - predicted);
    }
    // Predictive OFC: carry the estimate forward to t + d_m, when the command issued now
    // reaches the plant, with the commands already applied and those still in flight.
    State estimate = xhat;
    for (int age = horizon; age >= 1; --age) estimate = d.Ah * estimate + d.Bh * issued.ago(age);
    const Input u = -d.lqr_gain * estimate;
    u_prev = u;
    const Input applied = motor_delay == 0 ? u : issued.ago(motor_delay);
    issued.step(u);
    Input z;
    z(0) = applied(0) + noise.steer * random.next_normal();
    z(1) = applied(1) + noise.hip * random.next_normal();
    x = integrator.advance(plant, x, plant.derivative(x, z, cache), z, h);
    // The end state's cache serves its outputs here and the first stage of the next interval.
    cache = plant.cache(x);

    const double t = (k + 1) * h;
    const double kappa = plant.curvature(x, cache);
    const double lean = plant.cog_lean(x, cache);
    trace.record(t, x, estimate, z, kappa, lean);
    if (outcome.end_of_interval(k, t, x, kappa, lean)) break;
  }
  return outcome.finish();
}

// [W]'s delayed PD rider on the SDP with the steering angle imposed (MODEL.md section 5).
// The same timing and noise as the OFC loop: at the start of interval k the sensors take
// y_k = x_k + noise; the rider's laws read the measurements of d earlier for each of its
// delays (rounded to whole intervals, like the OFC's; before t = 0 the sensors report the
// noise-free initial state); the steering angle and hip torque they give, plus motor noise,
// are held over the interval.
template <typename Integrator, typename Trace>
TrialResult simulate_pd_rider(const PreparedPoint& point, const SdpImposedSteerPlant& plant,
                              Integrator integrator, const TrialKey& key, Trace& trace) {
  const TrialSettings& settings = point.spec.trial;
  const ControllerSpec& controller = point.spec.controller;
  const double h = settings.control_interval();
  const int intervals = static_cast<int>(std::llround(settings.duration / h));
  const NoiseScales noise = noise_scales(controller, h);
  NormalStream random(key);

  const std::array<PdFeedbackTerm, 5> terms =
      pd_feedback_terms(controller.rider, controller.speed_fraction * point.spec.model.speed);
  std::array<int, 5> ages{};  // age in the history line of each path's measurement: delay + 1
  int longest = 1;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    ages[i] = delay_intervals(terms[i].delay, h) + 1;
    longest = std::max(longest, ages[i]);
  }

  State x = State::Zero();
  x(1) = settings.initial_lean;
  DelayLine<State, max_delay_intervals + 1> sensed(longest, x);
  TrialOutcomeRecorder outcome(settings);
  trace.record(0.0, x, x, Input::Zero(), 0.0, 0.0);
  SdpImposedSteerPlant::Cache cache = plant.cache(x);

  for (int k = 0; k < intervals; ++k) {
    State y_now;
    for (int i = 0; i < 6; ++i) y_now(i) = x(i) + noise.sensor * random.next_normal();
    sensed.step(y_now);
    Input u = Input::Zero();
    for (std::size_t i = 0; i < terms.size(); ++i) u += terms[i].gain * sensed.ago(ages[i]);
    Input z;
    z(0) = u(0) + noise.steer * random.next_normal();
    z(1) = u(1) + noise.hip * random.next_normal();
    // Impose the steering angle; its mean rate of change since the last interval is kept in
    // x(3) for the steering-rate record (the plant's dynamics do not read it).
    x(3) = (z(0) - x(0)) / h;
    plant.impose_steering(x, cache, z(0));
    x = integrator.advance(plant, x, plant.derivative(x, z, cache), z, h);
    cache = plant.cache(x);

    const double t = (k + 1) * h;
    const double kappa = plant.curvature(x, cache);
    const double lean = plant.cog_lean(x, cache);
    trace.record(t, x, sensed.ago(1), z, kappa, lean);
    if (outcome.end_of_interval(k, t, x, kappa, lean)) break;
  }
  return outcome.finish();
}

template <typename Trace>
TrialResult dispatch(const PreparedPoint& point, const TrialKey& key, Trace& trace) {
  const TrialSettings& settings = point.spec.trial;
  const ModelSpec& model = point.spec.model;
  // Plant and integrator are chosen once per trial; the loop itself is monomorphic.
  auto with_plant = [&](const auto& plant) {
    if (settings.integrator == IntegratorKind::rk4) {
      return simulate(point, plant, Rk4Integrator(settings.rk4_substeps), key, trace);
    }
    return simulate(
        point, plant,
        DormandPrinceIntegrator(settings.relative_tolerance, settings.absolute_tolerance), key,
        trace);
  };
  if (point.spec.controller.kind == ControllerKind::pd_delay) {
    const SdpImposedSteerPlant plant(model);  // validate() allows the SDP only
    if (settings.integrator == IntegratorKind::rk4) {
      return simulate_pd_rider(point, plant, Rk4Integrator(settings.rk4_substeps), key, trace);
    }
    return simulate_pd_rider(
        point, plant,
        DormandPrinceIntegrator(settings.relative_tolerance, settings.absolute_tolerance), key,
        trace);
  }
  if (model.kind == ModelKind::sdp) return with_plant(SdpPlant(model));
  return with_plant(BdpPlant(model));
}

}  // namespace

PreparedPoint prepare_point(const PointSpec& spec) {
  throw_if_invalid(spec);
  // The PD rider has no internal model; its PreparedPoint carries no design.
  if (spec.controller.kind == ControllerKind::pd_delay) return PreparedPoint{spec, LqgDesign{}};
  return PreparedPoint{spec, design_lqg(spec)};
}

TrialResult run_trial(const PreparedPoint& point, const TrialKey& key) {
  NoTrace trace;
  return dispatch(point, key, trace);
}

TrialResult run_trial_traced(const PreparedPoint& point, const TrialKey& key,
                             std::vector<TraceSample>& trace) {
  trace.clear();
  trace.reserve(
      static_cast<std::size_t>(point.spec.trial.duration / point.spec.trial.control_interval()) +
      2);
  VectorTrace recorder{trace};
  return dispatch(point, key, recorder);
}

}  // namespace bikeofc::core
