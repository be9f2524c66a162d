#pragma once
// [W]'s balance metric (Eqs 11-12): the net balancing torque F(q, delta, delta') that the
// rider's body movement would have to supply for the bikebot's roll to stay at its
// equilibrium, as [W] print it, and BM, its mean magnitude over a trial.

#include <cmath>
#include <span>

#include "bikebot_model.hpp"
#include "bikeofc/core/trial.hpp"
#include "lanes/lane_math.hpp"

namespace bikeofc::core {

/// [W] (11) term by term as printed (its h_s h_h cos(2 phi_b + phi_h) in the yaw-rate term
/// included), with psi' and psi'' from (1)-(2) and u_delta from (3), the product's
/// bikebot_rates' own definitions. `steer` and `steer_rate` are delta and delta' [rad, rad/s].
/// Written once over the lane type (lanes.hpp) with the product's own trigonometry
/// (lane_math.hpp).
template <typename V>
V lane_balance_torque(const BikebotConstants& c, const V& phi_b, const V& phi_h, const V& rate_b,
                      const V& steer, const V& steer_rate) {
  const V u_s = lane_tan(steer);
  const V cos_steer = lane_cos(steer);
  const V u_s_rate = steer_rate / (cos_steer * cos_steer);
  const LaneSinCos<V> lower = lane_sincos(phi_b);
  const LaneSinCos<V> absolute = lane_sincos(V(phi_b + phi_h));
  const V cos_twice = lane_cos(V(2.0 * phi_b + phi_h));
  const V &sb = lower.sin, &cb = lower.cos;
  const V &sbh = absolute.sin, &cbh = absolute.cos;
  const V yaw_rate = c.yaw_gain * u_s / cb;
  const V yaw_acceleration = c.yaw_gain * (u_s_rate + u_s * (sb / cb) * rate_b) / cb;
  const V u_delta = -c.trail_torque * u_s;
  return -(c.mb * c.hb * c.hb * sb * cb +
           c.mh * (c.hh * c.hh * sbh * cbh + c.hs * c.hh * cos_twice)) *
             yaw_rate * yaw_rate +
         (c.mb * c.hb * c.lb * cb + c.mh * c.hs * c.ls * cb + c.mh * c.hh * c.ls * cbh) *
             yaw_acceleration +
         (c.mb * c.hb * cb + c.mh * c.hs * cb + c.mh * c.hh * cbh) * c.speed * yaw_rate -
         (c.mb * c.hb * sb + c.mh * c.hs * sb + c.mh * c.hh * sbh) * c.gravity - u_delta;
}

/// F of (11) on the trial's state x = [delta, phi_b, phi_b + phi_h, delta', phi_b', ...]
/// (indexed by [], an Eigen vector or a lane state): the one place that reads (11)'s
/// arguments off the state, for balance_metric() and the trial loops' BM.
template <typename V, typename StateVector>
V balance_torque_of_state(const BikebotConstants& c, const StateVector& x) {
  return lane_balance_torque<V>(c, x[1], V(x[2] - x[1]), x[4], x[0], x[3]);
}

/// lane_balance_torque on doubles.
inline double bikebot_balance_torque(const BikebotConstants& c, double phi_b, double phi_h,
                                     double rate_b, double steer, double steer_rate) {
  return lane_balance_torque<double>(c, phi_b, phi_h, rate_b, steer, steer_rate);
}

/// BM = (1 / (t2 - t1)) * integral of |F| dt, (12), over a bikebot trial's trace (the trial
/// state [delta, phi_b, phi_b + phi_h, delta', phi_b', ...]): the mean of |F| over the samples
/// at the ends of the intervals, k = 1..N, as the product's other trial measures (MODEL.md
/// section 6 item 6), delta' being the steering's rate over the interval that ends there. The
/// trial loop accumulates the same sum in the same order (trial_outcome_recorder.hpp), so a
/// trial's TrialResult::balance_metric is this over its trace bit for bit (except that a
/// last state that is not finite is counted but not summed there, as by the RMS measures).
inline double balance_metric(const BikebotConstants& c, std::span<const TraceSample> trace) {
  if (trace.size() < 2) return 0.0;
  double sum = 0.0;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    sum += std::abs(balance_torque_of_state<double>(c, trace[k].state));
  }
  return sum / static_cast<double>(trace.size() - 1);
}

}  // namespace bikeofc::core
