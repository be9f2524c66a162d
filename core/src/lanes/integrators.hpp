#pragma once
// Integration of the plant over one control interval with the input held constant
// (MODEL.md section 4), on a batch of trials, one per lane of the lane type V (lanes.hpp; V =
// double is one trial): each lane takes the steps it takes for its trial alone
// (docs/ARCHITECTURE.md, "Bit identity"). Templates over the plant type: no virtual call per step,
// no allocation, fixed-size vectors.

#include <algorithm>
#include <array>
#include <cmath>

#include "lane_algebra.hpp"
#include "lane_math.hpp"

namespace bikeofc::core {

/// The Butcher tableau of Dormand and Prince (1980), and the differences between the 5th-
/// and 4th-order weights (the local error estimate).
namespace dopri5 {
constexpr double a21 = 1.0 / 5.0;
constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                 a54 = -212.0 / 729.0;
constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                 a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0, b5 = -2187.0 / 6784.0,
                 b6 = 11.0 / 84.0;
constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                 e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
}  // namespace dopri5

/// The step-size control of Dormand-Prince over the intervals (the error norm and step-size
/// rule of Hairer, Norsett and Wanner, Solving ODEs I, II.4): the step size is carried from one
/// interval to the next. A lane's state changes only in the lanes a call is told to act on.
template <typename V>
class DormandPrinceStepControl {
 public:
  using Mask = decltype(V(0.0) < V(0.0));  // bool on doubles
  /// A judged step: accepted (its state taken), or failed (the trial's state is lost: not
  /// finite, or the step size collapsed); neither: rejected, to be retried smaller.
  struct Judgement {
    Mask accepted, failed;
  };

  /// A new trial in `lane`: its step size starts afresh.
  void start_lane(int lane) { set_lane(step_, lane, 0.0); }

  /// Starts an interval in the lanes `take`.
  void begin_interval(const Mask& take, double interval) {
    step_ = lane_select(Mask(take & (step_ <= 0.0)), V(interval), step_);
    t_ = lane_select(take, V(0.0), t_);
  }
  Mask interval_done(double interval) const { return !((V(interval) - t_) > 1e-12 * interval); }
  /// The size of each lane's next step: its carried one, or what remains of the interval.
  V next_step(double interval) {
    const V remaining = V(interval) - t_;
    last_ = step_ >= remaining;
    h_ = lane_select(last_, remaining, step_);
    return h_;
  }
  /// The step-size factor 0.9 norm^(-1/5) of an error norm, with the safety factor and bounds
  /// of Hairer et al.: the power by the product's own exp and log (lane_math.hpp), not the C
  /// library's pow. Beyond |log norm| = 50 the factor is clamped anyway, so a norm below the
  /// normal range (or zero) has the largest. Meaningless for a norm that is not finite.
  static V step_factor(const V& norm) {
    const auto clamp = [](const V& v, double low, double high) {
      return lane_select(v < low, V(low), lane_select(V(high) < v, V(high), v));
    };
    const auto normal = (norm >= 0x1p-1022) & (norm <= 0x1.fffffffffffffp+1023);
    const V logarithm = lane_log_of_normal(lane_select(normal, norm, V(1.0)));
    const V exponent = lane_select(normal, clamp(-0.2 * logarithm, -10.0, 10.0), V(10.0));
    return lane_select(norm == 0.0, V(5.0), clamp(0.9 * lane_exp(exponent), 0.2, 5.0));
  }

  /// Judges, in the lanes `running`, the step of next_step() by its error norm. The step
  /// factor is computed only if a lane uses it: not a failed step, nor an accepted one cut
  /// short to land on the interval end (with a step size above the interval, most steps of
  /// a smooth trial).
  Judgement judge(const V& norm, double interval, const Mask& running) {
    const Mask finite = lane_abs(norm) <= 0x1.fffffffffffffp+1023;
    const Mask accepted = running & finite & (norm <= 1.0);
    const Mask rejected = running & finite & !(norm <= 1.0);
    // An accepted step cut short to land on the interval end says nothing about the next.
    const Mask carried = accepted & ((!last_) | (h_ == step_));
    const V factor = lane_any(Mask(carried | rejected)) ? step_factor(norm) : V(0.0);
    t_ = lane_select(accepted, t_ + h_, t_);
    step_ = lane_select(carried, h_ * factor, step_);
    step_ = lane_select(rejected, h_ * lane_select(factor < 1.0, factor, V(1.0)), step_);
    const Mask collapsed = rejected & (step_ < 1e-14 * interval);
    return {accepted, Mask((running & !finite) | collapsed)};
  }

 private:
  V step_ = V(0.0);
  V t_ = V(0.0);
  V h_ = V(0.0);
  Mask last_{};
};

/// Classical fourth-order Runge-Kutta with a fixed number of equal steps per interval; every
/// lane takes the same steps.
template <typename V>
class Rk4Lanes {
 public:
  explicit Rk4Lanes(int substeps) : substeps_(substeps) {}

  void start_lane(int) {}

  template <typename Plant>
  LaneState<V> advance(const Plant& plant, const LaneState<V>& x0, const LaneState<V>& rate0,
                       const LaneInput<V>& z, double interval, const ActiveLanes<V>& active) {
    const double step = interval / substeps_;
    const double half = 0.5 * step;
    const double sixth = step / 6.0;
    LaneState<V> x = x0;
    LaneState<V> arg;
    for (int s = 0; s < substeps_; ++s) {
      const LaneState<V> k1 = s == 0 ? rate0 : plant.derivative(x, z, active);
      for (int i = 0; i < 6; ++i) arg[i] = x[i] + half * k1[i];
      const LaneState<V> k2 = plant.derivative(arg, z, active);
      for (int i = 0; i < 6; ++i) arg[i] = x[i] + half * k2[i];
      const LaneState<V> k3 = plant.derivative(arg, z, active);
      for (int i = 0; i < 6; ++i) arg[i] = x[i] + step * k3[i];
      const LaneState<V> k4 = plant.derivative(arg, z, active);
      for (int i = 0; i < 6; ++i) x[i] = x[i] + sixth * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    return x;
  }

 private:
  int substeps_;
};

/// Adaptive Dormand-Prince 5(4) (the method of MATLAB's ode45) with the step-size control
/// above. Each interval starts afresh because the input jumps at its start (so the FSAL stage
/// is reused only within an interval). Each lane has its own step sizes, accepts or rejects its
/// own steps and fails alone (its state NaN); a lane whose interval is done (or that runs no trial)
/// waits, its stages computed with a zero step and discarded, until the last lane is done.
template <typename V>
class DormandPrinceLanes {
 public:
  DormandPrinceLanes(double relative_tolerance, double absolute_tolerance)
      : rtol_(relative_tolerance), atol_(absolute_tolerance) {}

  /// A new trial in `lane`: its step size starts afresh, as a new scalar integrator's.
  void start_lane(int lane) { control_.start_lane(lane); }

  template <typename Plant>
  LaneState<V> advance(const Plant& plant, const LaneState<V>& x0, const LaneState<V>& rate0,
                       const LaneInput<V>& z, double interval, const ActiveLanes<V>& active) {
    using namespace dopri5;
    using Mask = typename DormandPrinceStepControl<V>::Mask;
    const Mask wanted = Lanes<V>::mask(active);
    control_.begin_interval(wanted, interval);
    Mask running = wanted & !control_.interval_done(interval);
    Mask failed = Lanes<V>::mask({});  // no lane
    LaneState<V> x = x0;
    LaneState<V> k1 = rate0;
    LaneState<V> arg, x_new, error;
    while (lane_any(running)) {
      // A lane that waits steps by zero.
      const V h = lane_select(running, control_.next_step(interval), V(0.0));
      const ActiveLanes<V> stepping = Lanes<V>::bools(running);
      // The stage sums in the order the golden trials were recorded in (Eigen's expressions).
      for (int i = 0; i < 6; ++i) arg[i] = x[i] + h * (a21 * k1[i]);
      const LaneState<V> k2 = plant.derivative(arg, z, stepping);
      for (int i = 0; i < 6; ++i) arg[i] = x[i] + h * (a31 * k1[i] + a32 * k2[i]);
      const LaneState<V> k3 = plant.derivative(arg, z, stepping);
      for (int i = 0; i < 6; ++i) arg[i] = x[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
      const LaneState<V> k4 = plant.derivative(arg, z, stepping);
      for (int i = 0; i < 6; ++i)
        arg[i] = x[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
      const LaneState<V> k5 = plant.derivative(arg, z, stepping);
      for (int i = 0; i < 6; ++i)
        arg[i] = x[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
      const LaneState<V> k6 = plant.derivative(arg, z, stepping);
      for (int i = 0; i < 6; ++i)
        x_new[i] = x[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
      const LaneState<V> k7 = plant.derivative(x_new, z, stepping);
      LaneState<V> ratio;
      for (int i = 0; i < 6; ++i) {
        error[i] =
            h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
        const V scale = atol_ + rtol_ * lane_max(lane_abs(x[i]), lane_abs(x_new[i]));
        ratio[i] = error[i] / scale;
      }
      const V norm = lane_sqrt(lane_squared_norm(ratio) / 6.0);
      const auto judged = control_.judge(norm, interval, running);
      for (int i = 0; i < 6; ++i) {
        x[i] = lane_select(judged.accepted, x_new[i], x[i]);
        k1[i] = lane_select(judged.accepted, k7[i], k1[i]);
      }
      failed = failed | judged.failed;
      running = running & !judged.failed & !(judged.accepted & control_.interval_done(interval));
    }
    if (lane_any(failed))
      for (int i = 0; i < 6; ++i) x[i] = lane_select(failed, V(std::nan("")), x[i]);
    return x;
  }

 private:
  double rtol_;
  double atol_;
  DormandPrinceStepControl<V> control_;
};

}  // namespace bikeofc::core
