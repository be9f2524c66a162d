#pragma once
// Integration of the plant over one control interval with the input held constant
// (MODEL.md section 4). Templates over the plant type: no virtual call per step, no
// allocation, fixed-size vectors.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "lane_algebra.hpp"
#include "lane_math.hpp"

namespace bikeofc::core {

using State = Eigen::Matrix<double, 6, 1>;
using Input = Eigen::Vector2d;

/// Classical fourth-order Runge-Kutta with a fixed number of equal steps per interval.
class Rk4Integrator {
 public:
  explicit Rk4Integrator(int substeps) : substeps_(substeps) {}

  template <typename Plant>
  State advance(const Plant& plant, const State& x0, const Input& z, double interval) {
    return advance(plant, x0, plant.derivative(x0, z), z, interval);
  }

  /// As above, with f(x0, z) already known (the trial loop computes it with cached values).
  template <typename Plant>
  State advance(const Plant& plant, const State& x0, const State& rate0, const Input& z,
                double interval) {
    const double step = interval / substeps_;
    State x = x0;
    for (int i = 0; i < substeps_; ++i) {
      const State k1 = i == 0 ? rate0 : plant.derivative(x, z);
      const State k2 = plant.derivative(x + (0.5 * step) * k1, z);
      const State k3 = plant.derivative(x + (0.5 * step) * k2, z);
      const State k4 = plant.derivative(x + step * k3, z);
      x += (step / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return x;
  }

 private:
  int substeps_;
};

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
/// interval to the next. Written once over the lane type V (lanes.hpp): the scalar integrator
/// controls its one trial with V = double, the batched one (batched_integrators.hpp) every
/// lane's trial at once, each lane by the same operations, so both take the same steps. A
/// lane's state changes only in the lanes a call is told to act on.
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

/// Adaptive Dormand-Prince 5(4) (the method of MATLAB's ode45) with the step-size control
/// above. Each interval starts afresh because the input jumps at its start (so the FSAL
/// stage is reused only within an interval).
class DormandPrinceIntegrator {
 public:
  DormandPrinceIntegrator(double relative_tolerance, double absolute_tolerance)
      : rtol_(relative_tolerance), atol_(absolute_tolerance) {}

  template <typename Plant>
  State advance(const Plant& plant, const State& x0, const Input& z, double interval) {
    return advance(plant, x0, plant.derivative(x0, z), z, interval);
  }

  /// As above, with f(x0, z) already known (the trial loop computes it with cached values).
  template <typename Plant>
  State advance(const Plant& plant, const State& x0, const State& rate0, const Input& z,
                double interval) {
    using namespace dopri5;
    control_.begin_interval(true, interval);
    State x = x0;
    State k1 = rate0;
    while (!control_.interval_done(interval)) {
      const double h = control_.next_step(interval);
      const State k2 = plant.derivative(x + h * (a21 * k1), z);
      const State k3 = plant.derivative(x + h * (a31 * k1 + a32 * k2), z);
      const State k4 = plant.derivative(x + h * (a41 * k1 + a42 * k2 + a43 * k3), z);
      const State k5 = plant.derivative(x + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4), z);
      const State k6 =
          plant.derivative(x + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5), z);
      const State x_new = x + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
      const State k7 = plant.derivative(x_new, z);
      const State error = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
      const State scale =
          (atol_ + rtol_ * x.cwiseAbs().cwiseMax(x_new.cwiseAbs()).array()).matrix();
      const double norm = std::sqrt(error.cwiseQuotient(scale).squaredNorm() / 6.0);
      const auto judged = control_.judge(norm, interval, true);
      if (judged.failed) return State::Constant(std::nan(""));
      if (judged.accepted) {
        x = x_new;
        k1 = k7;
        ++accepted_steps_;
      } else {
        ++rejected_steps_;
      }
    }
    return x;
  }

  long accepted_steps() const { return accepted_steps_; }
  long rejected_steps() const { return rejected_steps_; }

 private:
  double rtol_;
  double atol_;
  DormandPrinceStepControl<double> control_;
  long accepted_steps_ = 0;
  long rejected_steps_ = 0;
};

}  // namespace bikeofc::core
