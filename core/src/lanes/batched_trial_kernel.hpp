#pragma once
// The closed-loop trial of [M] Fig 4 (MODEL.md section 4), the product's one trial loop: a
// batch of trials of one point, one per lane of the lane type V (issues 13 and 30), written
// once and compiled once per instruction set (batched_trial.cpp for doubles and the portable
// SSE2 batch, isa/*.cpp for AVX2 and AVX-512, lane_isas.hpp). At width 1 (V = double) it is
// run_trial (trial.cpp). Every width gives each trial the same bits (docs/ARCHITECTURE.md,
// "Bit identity"). A lane whose trial ends takes the next trial of the batch, so trials that
// skid early cost no more than their intervals.
//
// run_in_lanes and each loop it runs (simulate_lanes, one function per law, plant and
// integrator, so that each is optimised alone) are flattened: every inline function they call
// is compiled into them, so that an instruction-set translation unit emits no out-of-line copy
// of a function the portable code shares, which the linker could pick for the portable path
// (checked on the objects by tests/core/check_lane_isa_objects.cmake). A sanitizer build has
// no instruction-set units (core/CMakeLists.txt) and does not flatten: instrumented, one
// flattened kernel took over a quarter of an hour to compile.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "../ofc_controller_step.hpp"
#include "bikeofc/core/trial.hpp"
#include "delay_line.hpp"
#include "integrators.hpp"
#include "lane_plants.hpp"
#include "noise_scales.hpp"
#include "random_stream.hpp"
#include "trial_outcome_recorder.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define BIKEOFC_LANE_FLATTEN
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define BIKEOFC_LANE_FLATTEN
#endif
#endif
#ifndef BIKEOFC_LANE_FLATTEN
#define BIKEOFC_LANE_FLATTEN [[gnu::flatten]]
#endif

namespace bikeofc::core::lane_kernel {

/// [M]'s OFC in lanes: the estimator, the delays and the LQR command of every lane.
template <typename V>
class LaneOfcLaw {
 public:
  LaneOfcLaw(const PreparedPoint& point, double h)
      : timing_(ofc_timing(point.spec.controller.ofc(), h)),
        design_(point.design()),
        sensed_(timing_.sensory, LaneState<V>{}),
        issued_(timing_.sensory + timing_.motor + 1, LaneInput<V>{}) {}

  void start_lane(int lane, const State& x0) {
    set_lane(xhat_, lane, State::Zero());
    set_lane(estimate_, lane, State::Zero());
    sensed_.for_each_value([&](LaneState<V>& value) { set_lane(value, lane, x0); });
    issued_.for_each_value([&](LaneInput<V>& value) { set_lane(value, lane, Input::Zero()); });
  }

  /// The command the plant receives over this interval, from this interval's measurement.
  LaneInput<V> command(const LaneState<V>& y_now) {
    const LaneState<V> y = sensed_.step(y_now);
    const auto command_ago = [this](int age) -> const LaneInput<V>& { return issued_.ago(age); };
    const LaneInput<V> u = ofc_controller_step(design_, timing_, xhat_, y, command_ago, estimate_);
    const LaneInput<V> applied = timing_.motor == 0 ? u : issued_.ago(timing_.motor);
    issued_.step(u);
    return applied;
  }

  /// The estimate the LQR gain was last applied to (predicted, for predictive OFC); zero
  /// before the first interval.
  const LaneState<V>& estimate() const { return estimate_; }

 private:
  OfcTiming timing_;
  LaneLqg<V> design_;
  LaneState<V> xhat_{}, estimate_{};
  DelayLine<LaneState<V>, max_delay_intervals> sensed_;
  DelayLine<LaneInput<V>, 2 * max_delay_intervals + 1> issued_;
};

/// [W]'s delayed PD rider in lanes (MODEL.md sections 5 and 7): each path's gain on the
/// measurement of its own delay, summed in path order (u = 0, then u += G_i y_i).
template <typename V>
class LanePdLaw {
 public:
  LanePdLaw(const PdFeedbackPaths& terms, double h)
      : gains_{LaneMatrix<V, 2, 6>(terms[0].gain), LaneMatrix<V, 2, 6>(terms[1].gain),
               LaneMatrix<V, 2, 6>(terms[2].gain), LaneMatrix<V, 2, 6>(terms[3].gain),
               LaneMatrix<V, 2, 6>(terms[4].gain)},
        sensed_(longest_age(terms, h), LaneState<V>{}) {
    for (std::size_t i = 0; i < terms.size(); ++i)
      ages_[i] = delay_intervals(terms[i].delay, h) + 1;
  }

  void start_lane(int lane, const State& x0) {
    sensed_.for_each_value([&](LaneState<V>& value) { set_lane(value, lane, x0); });
  }

  LaneInput<V> command(const LaneState<V>& y_now) {
    sensed_.step(y_now);
    LaneInput<V> u{V(0.0), V(0.0)};
    for (std::size_t i = 0; i < gains_.size(); ++i) {
      const LaneInput<V> term = lane_product(gains_[i], sensed_.ago(ages_[i]));
      for (int j = 0; j < 2; ++j) u[j] = u[j] + term[j];
    }
    return u;
  }

  /// The rider's newest measurement (the initial state before the first interval).
  const LaneState<V>& estimate() const { return sensed_.ago(1); }

 private:
  static int longest_age(const PdFeedbackPaths& terms, double h) {
    int longest = 1;
    for (const PdFeedbackTerm& term : terms)
      longest = std::max(longest, delay_intervals(term.delay, h) + 1);
    return longest;
  }
  std::array<LaneMatrix<V, 2, 6>, 5> gains_;
  std::array<int, 5> ages_{};
  DelayLine<LaneState<V>, max_delay_intervals + 1> sensed_;
};

/// What the loop records of a trial's intervals: nothing (every batched and untraced run; the
/// calls compile to nothing), or, at width 1, run_trial_traced's samples (TraceSample).
struct NoTrace {
  static constexpr bool on = false;
};
struct VectorTrace {
  static constexpr bool on = true;
  std::vector<TraceSample>& samples;
  void record(double t, const LaneState<double>& x, const LaneState<double>& estimate,
              const LaneInput<double>& z, double kappa, double lean) const {
    TraceSample& s = samples.emplace_back();
    s.time = t;
    for (int i = 0; i < 6; ++i) {
      s.state(i) = x[static_cast<std::size_t>(i)];
      s.estimate(i) = estimate[static_cast<std::size_t>(i)];
    }
    s.input = Input(z[0], z[1]);
    s.curvature = kappa;
    s.cog_lean = lean;
  }
};

/// One trial in a lane: which one and how far it has come (its noise, its record and its
/// controller's state are its lane's of the kernel's).
struct LaneTrial {
  std::size_t index;  // into the batch's keys and results
  int interval;       // the next interval to simulate
};

/// The closed loop in lanes, with the controller's law `Law` (LaneOfcLaw or
/// LanePdLaw) on a lane plant, each interval recorded by `trace` (NoTrace, or at width 1 a
/// VectorTrace).
template <typename V, typename Law, typename LanePlant, typename Integrator, typename Trace>
[[gnu::noinline]] BIKEOFC_LANE_FLATTEN void simulate_lanes(
    const PreparedPoint& point, Law law, const LanePlant& plant, Integrator integrator,
    std::span<const TrialKey> keys, std::span<TrialResult> results, const Trace& trace) {
  constexpr int width = lane_width<V>;
  static_assert(!Trace::on || width == 1, "a trace records one trial: width 1");
  const TrialSettings& settings = point.spec.trial;
  const double h = settings.control_interval();
  const int intervals = static_cast<int>(std::llround(settings.duration / h));
  const NoiseScales noise = noise_scales(point.spec.controller, h);
  // With no interval to simulate a trial's result is the recorder's at the start.
  if (intervals <= 0) {
    if constexpr (Trace::on) {
      LaneState<V> x0{};
      x0[1] = settings.initial_lean;
      trace.record(0.0, x0, x0, {}, 0.0, 0.0);
    }
    for (std::size_t i = 0; i < keys.size(); ++i)
      results[i] = LaneOutcomeRecorder<double>(settings, has_balance_torque<LanePlant>)
                       .result(0, 0, false, false, 0.0);
    return;
  }

  // The state of every lane; a trial's initial values are set in its lane as it starts
  // (start()).
  LaneState<V> x{};
  typename LanePlant::Cache cache{};
  std::array<std::optional<LaneTrial>, width> lanes;
  LaneNormalStreams<V> streams;
  LaneOutcomeRecorder<V> recorder(settings, has_balance_torque<LanePlant>);
  std::size_t next = 0;

  // Starts the next trial of the batch in `lane` (or leaves it idle when none is left).
  const auto start = [&](int lane) {
    auto& slot = lanes[static_cast<std::size_t>(lane)];
    slot.reset();
    if (next == keys.size()) return;
    slot.emplace(LaneTrial{next, 0});
    recorder.start_lane(lane);
    streams.start_lane(lane, noise_key(keys[next], settings.random_numbers));
    ++next;
    State x0 = State::Zero();
    x0(1) = settings.initial_lean;
    set_lane(x, lane, x0);
    law.start_lane(lane, x0);
    plant.start_lane(cache, lane, x0);
    integrator.start_lane(lane);
    if constexpr (Trace::on) trace.record(0.0, x, law.estimate(), {}, 0.0, 0.0);
  };
  for (int lane = 0; lane < width; ++lane) start(lane);

  ActiveLanes<V> active{};
  for (;;) {
    for (int lane = 0; lane < width; ++lane) active[lane] = lanes[lane].has_value();
    if (std::find(active.begin(), active.end(), true) == active.end()) break;

    // Each lane's noise of this interval (six sensors, then the steering and the hip), all
    // lanes' streams stepped at once. An idle lane's is zero.
    const std::array<V, 8> normals = streams.template next_normals<4>(active);
    LaneState<V> y_now;
    for (int i = 0; i < 6; ++i) y_now[i] = x[i] + noise.sensor * normals[i];
    const LaneInput<V> applied = law.command(y_now);
    LaneInput<V> z;
    z[0] = applied[0] + noise.steer * normals[6];
    z[1] = applied[1] + noise.hip * normals[7];
    // The rider's plants take the steering angle as imposed, for the interval.
    if constexpr (requires { plant.impose_steering(x, cache, z[0], h, active); })
      plant.impose_steering(x, cache, z[0], h, active);
    x = integrator.advance(plant, x, plant.derivative(x, z, cache), z, h, active);
    cache = plant.cache(x, active);

    V balance_torque(0.0);
    if constexpr (has_balance_torque<LanePlant>) balance_torque = plant.balance_torque(x, active);
    const V kappa = plant.curvature(x, cache, active);
    const V lean = plant.cog_lean(x, cache, active);
    if constexpr (Trace::on)
      trace.record((lanes[0]->interval + 1) * h, x, law.estimate(), z, kappa, lean);
    const auto ending =
        recorder.end_of_interval(x, kappa, lean, Lanes<V>::mask(active), balance_torque);
    const auto ended = Lanes<V>::bools(ending.ended);
    const auto fell = Lanes<V>::bools(ending.fell);
    for (int lane = 0; lane < width; ++lane) {
      if (!active[lane]) continue;
      LaneTrial& trial = *lanes[lane];
      const int recorded = trial.interval + 1;
      if (ended[lane] || recorded == intervals) {
        results[trial.index] =
            recorder.result(lane, recorded, ended[lane], fell[lane], recorded * h);
        start(lane);
      } else {
        trial.interval = recorded;
      }
    }
  }
}

template <typename V, typename Trace = NoTrace>
BIKEOFC_LANE_FLATTEN void run_in_lanes(const PreparedPoint& point, std::span<const TrialKey> keys,
                                       std::span<TrialResult> results, const Trace& trace = {}) {
  const TrialSettings& settings = point.spec.trial;
  const ModelSpec& model = point.spec.model;
  const double h = settings.control_interval();
  const auto simulate = [&](const auto& law, const auto& lane_plant) {
    if (settings.integrator == IntegratorKind::rk4) {
      simulate_lanes<V>(point, law, lane_plant, Rk4Lanes<V>(settings.rk4_substeps), keys, results,
                        trace);
    } else {
      simulate_lanes<V>(
          point, law, lane_plant,
          DormandPrinceLanes<V>(settings.relative_tolerance, settings.absolute_tolerance), keys,
          results, trace);
    }
  };
  if (const auto* terms = std::get_if<PdFeedbackPaths>(&point.law)) {
    if (model.kind == ModelKind::bikebot) {
      const BikebotImposedSteerPlant plant(model);
      simulate(LanePdLaw<V>(*terms, h), BikebotImposedSteerLanes<V>(plant));
    } else {
      const SdpPlant plant(model);
      simulate(LanePdLaw<V>(*terms, h), SdpImposedSteerLanes<V>(plant));
    }
  } else if (model.kind == ModelKind::sdp) {
    const SdpPlant plant(model);
    simulate(LaneOfcLaw<V>(point, h), SdpLanes<V>(plant));
  } else {
    const BdpPlant plant(model);
    simulate(LaneOfcLaw<V>(point, h), BdpLanes<V>(plant));
  }
}

}  // namespace bikeofc::core::lane_kernel
