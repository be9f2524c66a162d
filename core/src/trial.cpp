// The closed-loop trial of [M] Fig 4 (MODEL.md section 4).

#include "bikeofc/core/trial.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "bikeofc/core/check.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "delay_line.hpp"
#include "integrators.hpp"
#include "noise_scales.hpp"
#include "ofc_controller_step.hpp"
#include "plant.hpp"
#include "random_stream.hpp"
#include "trial_outcome_recorder.hpp"

namespace bikeofc::core {
namespace {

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

template <typename Plant, typename Integrator, typename Trace>
TrialResult simulate_ofc(const PreparedPoint& point, const LqgDesign& d, const Plant& plant,
                         Integrator integrator, const TrialKey& key, Trace& trace) {
  const TrialSettings& settings = point.spec.trial;
  const double h = settings.control_interval();
  const int intervals = static_cast<int>(std::llround(settings.duration / h));
  const NoiseScales noise = noise_scales(point.spec.controller, h);
  NormalStream random(noise_key(key, settings.random_numbers));

  // MODEL.md section 5: delays in whole control intervals. A zero delay passes values through
  // as plain copies, so the undelayed loop of section 4 is reproduced bit for bit
  // (tests/core/trial_golden_test.cpp).
  const OfcTiming timing = ofc_timing(point.spec.controller.ofc(), h);

  State x = State::Zero();
  x(1) = settings.initial_lean;
  State xhat = State::Zero();
  // Measurements on their way to the estimator; before t = 0 the sensors report the
  // (noise-free) initial state.
  DelayLine<State, max_delay_intervals> sensed(timing.sensory, x);
  // Efference copies of the issued commands u_{k-1}, ..., u_{k-d_s-d_m-1}: the plant receives
  // u_{k-d_m}; the estimator needs u_{k-1} ([M]'s u_prev) or, predictive, all of them. No
  // command before t = 0.
  DelayLine<Input, 2 * max_delay_intervals + 1> issued(timing.sensory + timing.motor + 1,
                                                       Input::Zero());
  const auto command_ago = [&issued](int age) -> const Input& { return issued.ago(age); };
  TrialOutcomeRecorder outcome(settings);
  trace.record(0.0, x, xhat, Input::Zero(), 0.0, 0.0);
  typename Plant::Cache cache = plant.cache(x);
  State estimate;

  for (int k = 0; k < intervals; ++k) {
    // Sensory input at t: y = C x + sqrt(h Xi) n2, C = I; the estimator gets the one from d_s
    // earlier.
    // The interval's eight variates at once (the same values as one by one): six sensors,
    // then the steering and the hip.
    const std::array<double, 8> normals = random.next_normals<8>();
    State y_now;
    for (int i = 0; i < 6; ++i) y_now(i) = x(i) + noise.sensor * normals[i];
    const State y = sensed.step(y_now);
    const Input u = ofc_controller_step(d, timing, xhat, y, command_ago, estimate);
    const Input applied = timing.motor == 0 ? u : issued.ago(timing.motor);
    issued.step(u);
    Input z;
    z(0) = applied(0) + noise.steer * normals[6];
    z(1) = applied(1) + noise.hip * normals[7];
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

// [W]'s delayed PD rider on a plant with the steering angle imposed (MODEL.md sections 5 and
// 7). The same timing and noise as the OFC loop: at the start of interval k the sensors take
// y_k = x_k + noise; the rider's laws read the measurements of d earlier for each of its
// delays (rounded to whole intervals, like the OFC's; before t = 0 the sensors report the
// noise-free initial state); the steering angle and hip torque they give, plus motor noise,
// are the plant's commands over the interval (the SDP's steering a step, the bikebot's a
// ramp that reaches the command at the interval's end; the hip torque held).
template <typename Plant, typename Integrator, typename Trace>
TrialResult simulate_pd_rider(const PreparedPoint& point, const PdFeedbackPaths& terms,
                              const Plant& plant, Integrator integrator, const TrialKey& key,
                              Trace& trace) {
  const TrialSettings& settings = point.spec.trial;
  const ControllerSpec& controller = point.spec.controller;
  const double h = settings.control_interval();
  const int intervals = static_cast<int>(std::llround(settings.duration / h));
  const NoiseScales noise = noise_scales(controller, h);
  NormalStream random(noise_key(key, settings.random_numbers));

  std::array<int, 5> ages{};  // age in the history line of each path's measurement: delay + 1
  int longest = 1;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    ages[i] = delay_intervals(terms[i].delay, h) + 1;
    longest = std::max(longest, ages[i]);
  }

  State x = State::Zero();
  x(1) = settings.initial_lean;
  DelayLine<State, max_delay_intervals + 1> sensed(longest, x);
  TrialOutcomeRecorder outcome(settings, has_balance_torque<Plant>);
  trace.record(0.0, x, x, Input::Zero(), 0.0, 0.0);
  typename Plant::Cache cache = plant.cache(x);

  for (int k = 0; k < intervals; ++k) {
    const std::array<double, 8> normals = random.next_normals<8>();  // as in the OFC loop
    State y_now;
    for (int i = 0; i < 6; ++i) y_now(i) = x(i) + noise.sensor * normals[i];
    sensed.step(y_now);
    Input u = Input::Zero();
    for (std::size_t i = 0; i < terms.size(); ++i) u += terms[i].gain * sensed.ago(ages[i]);
    Input z;
    z(0) = u(0) + noise.steer * normals[6];
    z(1) = u(1) + noise.hip * normals[7];
    // x(3) becomes the steering's rate of change over the interval, for the record.
    plant.impose_steering(x, cache, z(0), h);
    x = integrator.advance(plant, x, plant.derivative(x, z, cache), z, h);
    cache = plant.cache(x);

    const double t = (k + 1) * h;
    const double kappa = plant.curvature(x, cache);
    const double lean = plant.cog_lean(x, cache);
    trace.record(t, x, sensed.ago(1), z, kappa, lean);
    double balance_torque = 0.0;
    if constexpr (has_balance_torque<Plant>) balance_torque = plant.balance_torque(x);
    if (outcome.end_of_interval(k, t, x, kappa, lean, balance_torque)) break;
  }
  return outcome.finish();
}

// The integrator is chosen once per trial; the loop itself is monomorphic.
template <typename Simulate>
TrialResult with_integrator(const TrialSettings& settings, const Simulate& simulate) {
  if (settings.integrator == IntegratorKind::rk4)
    return simulate(Rk4Integrator(settings.rk4_substeps));
  return simulate(
      DormandPrinceIntegrator(settings.relative_tolerance, settings.absolute_tolerance));
}

template <typename Trace>
TrialResult dispatch(const PreparedPoint& point, const TrialKey& key, Trace& trace) {
  const TrialSettings& settings = point.spec.trial;
  const ModelSpec& model = point.spec.model;
  // The controller's law chooses the loop, the model the plant (validate() allows the PD
  // rider on the SDP and the bikebot, the OFC on the SDP and the BDP).
  if (const auto* terms = std::get_if<PdFeedbackPaths>(&point.law)) {
    auto on_plant = [&](const auto& plant) {
      return with_integrator(settings, [&](auto integrator) {
        return simulate_pd_rider(point, *terms, plant, integrator, key, trace);
      });
    };
    if (model.kind == ModelKind::bikebot) return on_plant(BikebotImposedSteerPlant(model));
    return on_plant(SdpImposedSteerPlant(model));
  }
  const LqgDesign& design = std::get<LqgDesign>(point.law);
  auto on_plant = [&](const auto& plant) {
    return with_integrator(settings, [&](auto integrator) {
      return simulate_ofc(point, design, plant, integrator, key, trace);
    });
  };
  if (model.kind == ModelKind::sdp) return on_plant(SdpPlant(model));
  return on_plant(BdpPlant(model));
}

}  // namespace

TrialKey noise_key(const TrialKey& key, RandomNumbers random_numbers) {
  switch (random_numbers) {
    case RandomNumbers::independent:
      return key;
    case RandomNumbers::common:
      // No sweep point has this index (point indices are signed 64-bit in the store), so a
      // common stream never coincides with an independent experiment's.
      return TrialKey{key.seed, ~std::uint64_t{0}, key.trial};
  }
  BIKEOFC_CHECK(false, "an unknown RandomNumbers value");
  return key;
}

const LqgDesign& PreparedPoint::design() const {
  BIKEOFC_CHECK(std::holds_alternative<LqgDesign>(law),
                "the LQG design of a point whose controller is not ofc");
  return std::get<LqgDesign>(law);
}

PreparedPoint prepare_point(const PointSpec& spec) {
  throw_if_invalid(spec);
  if (spec.controller.kind() == ControllerKind::pd_delay) {
    return PreparedPoint{spec,
                         pd_feedback_terms(spec.controller.pd_rider().delayed_rider(),
                                           spec.controller.speed_fraction * spec.model.speed)};
  }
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
