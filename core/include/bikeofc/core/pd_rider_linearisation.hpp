#pragma once
// [W]'s PD rider on the SDP (MODEL.md section 5), linearised at upright, in both forms: the
// sampled loop that run_trial simulates, and the continuous-time delay equation with [W]'s
// delays as they are.

#include <Eigen/Core>
#include <array>

#include "bikeofc/core/characteristic_roots.hpp"
#include "bikeofc/core/point_spec.hpp"

namespace bikeofc::core {

/// [W]'s PD rider on the SDP with the steering angle imposed, linearised at upright: the
/// lean state X = (phi1, phi2, phi1', phi2') with X' = A X + B [delta, T_phi], and the rider's
/// feedback paths u(t) = sum_i gains[i] X(t - delays[i]) (pd_feedback_terms restricted to X).
struct PdRiderLinearModel {
  Eigen::Matrix4d A;
  Eigen::Matrix<double, 4, 2> B;
  std::array<Eigen::Matrix<double, 2, 4>, 5> gains;
  std::array<double, 5> delays;  // [s]
};
/// @throws std::invalid_argument if validate(spec) fails or spec is not a pd_delay point.
PdRiderLinearModel pd_rider_linear_model(const PointSpec& spec);

/// The sampled PD loop of run_trial (laws evaluated every h on measurements n_i = round(tau_i
/// / h) intervals old, held over the interval), linearised and noise-free. State: X_k, then
/// for each feedback path with n_i > 0 and each input it drives (in pd_feedback_terms order,
/// steering before hip), the scalar signal c X of that path at ages 1..n_i (c the path's
/// gain row restricted to X).
Eigen::MatrixXd pd_rider_discrete_loop(const PointSpec& spec);

/// The continuous-time PD loop with [W]'s delays as they are (not rounded):
/// X'(t) = (A + B G_0) X(t) + sum_{i: tau_i > 0} B G_i X(t - tau_i).
DelayEquation pd_rider_delay_equation(const PointSpec& spec);

/// Rightmost roots of pd_rider_delay_equation(spec). `nodes` as for rightmost_roots: 24 is
/// enough for [W]'s delays (tests compare with 60).
CharacteristicRoots pd_rider_continuous_stability(const PointSpec& spec, int nodes = 24);

}  // namespace bikeofc::core
