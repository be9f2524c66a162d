#pragma once
// [W]'s balance metric (Eqs 11-12): the net balancing torque F(q, delta, delta') that the
// rider's body movement would have to supply for the bikebot's roll to stay at its
// equilibrium, as [W] print it, and BM, its mean magnitude over a trial.

#include <cmath>
#include <span>

#include "bikebot_model.hpp"
#include "bikeofc/core/trial.hpp"

namespace bikeofc::core {

/// [W] (11) term by term as printed (its h_s h_h cos(2 phi_b + phi_h) in the yaw-rate term
/// included), with psi' and psi'' from (1)-(2) and u_delta from (3), the product's
/// bikebot_rates' own definitions. `steer` and `steer_rate` are delta and delta' [rad, rad/s].
inline double bikebot_balance_torque(const BikebotConstants& c, double phi_b, double phi_h,
                                     double rate_b, double steer, double steer_rate) {
  const double u_s = std::tan(steer);
  const double u_s_rate = steer_rate / (std::cos(steer) * std::cos(steer));
  const double cb = std::cos(phi_b), sb = std::sin(phi_b);
  const double cbh = std::cos(phi_b + phi_h), sbh = std::sin(phi_b + phi_h);
  const double yaw_rate = c.yaw_gain * u_s / cb;
  const double yaw_acceleration = c.yaw_gain * (u_s_rate + u_s * (sb / cb) * rate_b) / cb;
  const double u_delta = -c.trail_torque * u_s;
  return -(c.mb * c.hb * c.hb * sb * cb +
           c.mh * (c.hh * c.hh * sbh * cbh + c.hs * c.hh * std::cos(2.0 * phi_b + phi_h))) *
             yaw_rate * yaw_rate +
         (c.mb * c.hb * c.lb * cb + c.mh * c.hs * c.ls * cb + c.mh * c.hh * c.ls * cbh) *
             yaw_acceleration +
         (c.mb * c.hb * cb + c.mh * c.hs * cb + c.mh * c.hh * cbh) * c.speed * yaw_rate -
         (c.mb * c.hb * sb + c.mh * c.hs * sb + c.mh * c.hh * sbh) * c.gravity - u_delta;
}

/// BM = (1 / (t2 - t1)) * integral of |F| dt, (12), over a bikebot trial's trace (the trial
/// state [delta, phi_b, phi_b + phi_h, delta', phi_b', ...]): the mean of |F| over the samples
/// at the ends of the intervals, k = 1..N, as the product's other trial measures (MODEL.md
/// section 6 item 6), delta' being the steering's rate over the interval that ends there.
inline double balance_metric(const BikebotConstants& c, std::span<const TraceSample> trace) {
  if (trace.size() < 2) return 0.0;
  double sum = 0.0;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    const auto& x = trace[k].state;
    sum += std::abs(bikebot_balance_torque(c, x(1), x(2) - x(1), x(4), x(0), x(3)));
  }
  return sum / static_cast<double>(trace.size() - 1);
}

}  // namespace bikeofc::core
