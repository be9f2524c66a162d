#pragma once
// [W]'s PD rider on the rider-bikebot (MODEL.md section 7), linearised at upright, in both
// forms: the sampled loop that run_trial simulates (the steering a ramp over each interval),
// and the continuous-time loop with [W]'s delays as they are, a delay equation of neutral
// type ([W] (8)-(10)).

#include <Eigen/Core>
#include <array>

#include "bikeofc/core/characteristic_roots.hpp"
#include "bikeofc/core/point_spec.hpp"

namespace bikeofc::core {

/// The bikebot with the steering angle imposed, linearised at upright, in the trial's lean
/// state X = (phi_b, phi_b + phi_h, phi_b', phi_b' + phi_h') (x(1, 2, 4, 5)):
/// X' = A X + B [delta, delta', u_h] (u_s = tan(delta) and u_s' = delta' / cos(delta)^2 are
/// delta and delta' to first order); the rider's feedback paths as in PdRiderLinearModel.
struct BikebotRiderLinearModel {
  Eigen::Matrix4d A;
  Eigen::Matrix<double, 4, 3> B;
  std::array<Eigen::Matrix<double, 2, 4>, 5> gains;
  std::array<double, 5> delays;  // [s]
};
/// @throws std::invalid_argument if validate(spec) fails; std::logic_error if spec is not a
/// pd_delay point on the bikebot.
BikebotRiderLinearModel bikebot_rider_linear_model(const PointSpec& spec);

/// The sampled loop (pd_sampled_loop) with the bikebot's state over one interval: X_k and
/// the steering angle delta_k at the interval's start, which moves at the constant rate
/// (command - delta_k) / h and reaches the command at its end.
Eigen::MatrixXd bikebot_rider_discrete_loop(const PointSpec& spec);

/// The continuous loop with delta(t) = sum_i g_i X(t - tau_i) and so delta'(t) = sum_i g_i
/// X'(t - tau_i): the angle gains' part of delta' is the delayed rates (retarded terms), the
/// rate gains' part the delayed roll accelerations (the neutral terms, [W]'s D_2 at tau4):
/// X'(t) + sum_j B_j X'(t - tau_j) = A0 X(t) + sum_i A_i X(t - tau_i).
/// @throws std::invalid_argument if a path without delay makes I - B_0 singular.
DelayEquation bikebot_rider_delay_equation(const PointSpec& spec);

}  // namespace bikeofc::core
