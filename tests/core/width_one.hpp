#pragma once
// The lane code at width 1 (the lane type double: one trial) driven by hand on Eigen's
// vectors, for the tests of a plant or an integrator.

#include <Eigen/Core>

#include "lanes/integrators.hpp"
#include "lanes/lane_algebra.hpp"

namespace bikeofc::test {

using Vector6 = Eigen::Matrix<double, 6, 1>;

inline core::LaneState<double> lanes_of(const Vector6& x) {
  return {x(0), x(1), x(2), x(3), x(4), x(5)};
}
inline core::LaneInput<double> lanes_of(const Eigen::Vector2d& z) { return {z(0), z(1)}; }
inline Vector6 vector_of(const core::LaneState<double>& x) {
  return (Vector6() << x[0], x[1], x[2], x[3], x[4], x[5]).finished();
}

/// The one lane, wanted.
inline constexpr core::ActiveLanes<double> one_lane{true};

/// x' = f(x, z) of a lane plant at width 1.
template <typename Plant>
Vector6 rate(const Plant& plant, const Vector6& x, const Eigen::Vector2d& z) {
  return vector_of(plant.derivative(lanes_of(x), lanes_of(z), one_lane));
}

/// One interval of `integrator` (Rk4Lanes<double> or DormandPrinceLanes<double>) on a lane
/// plant at width 1, z held.
template <typename Integrator, typename Plant>
Vector6 advance(Integrator& integrator, const Plant& plant, const Vector6& x0,
                const Eigen::Vector2d& z, double interval) {
  const core::LaneState<double> x = lanes_of(x0);
  const core::LaneInput<double> u = lanes_of(z);
  return vector_of(
      integrator.advance(plant, x, plant.derivative(x, u, one_lane), u, interval, one_lane));
}

}  // namespace bikeofc::test
