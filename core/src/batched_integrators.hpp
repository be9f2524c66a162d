#pragma once
// The integrators of integrators.hpp on a batch of trials, one per SIMD lane: each lane takes
// the steps, in the same operations and order, that the scalar integrator takes for its trial
// alone, so a trial's result does not depend on its batch-mates.

#include <array>
#include <cmath>

#include "integrators.hpp"
#include "lane_algebra.hpp"

namespace bikeofc::core {

/// Rk4Integrator in lanes: every lane takes the same steps.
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

/// DormandPrinceIntegrator in lanes: each lane has its own step sizes, accepts or rejects its
/// own steps and fails alone; a lane whose interval is done (or that runs no trial) waits,
/// its stages computed with a zero step and discarded, until the last lane is done.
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
      // The stage sums in the order of the scalar integrator's Eigen expressions.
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
