#pragma once
// The rider-bikebot of [W] (1)-(5) (MODEL.md section 7), in [W]'s coordinates: the state
// q_state = [phi_b, phi_h, phi_b', phi_h'] (the bikebot's roll and the upper body's roll
// relative to it) and the inputs w = [u_s, u_s', u_h]: u_s = tan(delta) and its rate, as [W]
// takes them, and the rider's hip torque.

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "bikeofc/core/model_spec.hpp"
#include "combined_cog.hpp"
#include "lanes/lane_math.hpp"

namespace bikeofc::core {

using BikebotState = Eigen::Matrix<double, 4, 1>;
using BikebotInput = Eigen::Vector3d;

/// The constants of the equations of motion, derived once from a ModelSpec.
struct BikebotConstants {
  double gravity, speed;
  double mb, hb, lb, Jb;        // the bikebot: mass, CoG height and forward position, roll inertia
  double hs, ls;                // the seat (the upper body's roll axis): height, forward position
  double mh, hh, Jh;            // the upper body: mass, CoG above the seat, roll inertia
  double yaw_gain;              // v cos(epsilon) / l: psi' = yaw_gain tan(delta) / cos(phi_b), (1)
  double curvature_gain;        // cos(epsilon) / l: the path curvature psi' / v
  double trail_torque;          // (m_b l_b + m_h l_s) g l_t cos(epsilon)^2 / l, (3)
  bool hip_on_upper_body_only;  // HipTorqueForm::upper_body: [u_h, u_h], else [W]'s [0, u_h]
};

BikebotConstants bikebot_constants(const ModelSpec& model);

/// [W]'s yaw rate (1) and the path curvature of the rear contact psi' / v.
/// On both lane types (lanes.hpp), by the product's own functions (lane_math.hpp).
template <typename V>
V bikebot_curvature(const BikebotConstants& c, const V& delta,
                    const std::type_identity_t<V>& phi_b) {
  return c.curvature_gain * lane_tan(delta) / lane_cos(phi_b);
}

/// sin and cos by the product's own functions on lane types, by std's (through ADL) on others
/// such as the AutoDiffScalar of the Jacobian.
template <typename Scalar>
LaneSinCos<Scalar> bikebot_sincos(const Scalar& angle) {
  if constexpr (is_lane_type<Scalar>) {
    return lane_sincos(angle);
  } else {
    using std::cos;
    using std::sin;
    return {sin(angle), cos(angle)};
  }
}

/// The combined CoG of the bikebot and the upper body (lean from the absolute roll angles
/// phi_b and phi_b + phi_h).
inline CombinedCog bikebot_combined_cog(const BikebotConstants& c) {
  return {c.mb, c.hb, c.hs, c.mh, c.hh};
}

/// q_state' = f(q_state, w): [W] (4) with (1), (2) (constant v) and (3) substituted, solved
/// for the accelerations. In the yaw-rotating frame that moves with the rear contact, each
/// mass m at forward position a and lateral offset y(q) feels the yaw acceleration
/// (m a psi'' dy/dq), the centripetal acceleration of the contact (m v psi' dy/dq) and the
/// centrifugal force (-m psi'^2 y dy/dq); with the Lagrangian double pendulum and gravity:
///   M(q) q'' + c(q, q') + psi'' b(q) + v psi' d(q) - psi'^2 e(q) + [T_trail u_s, 0]
///       - g [m_b h_b s_b + m_h (h_s s_b + h_h s_bh), m_h h_h s_bh] = Q,
/// psi' = yaw_gain u_s / c_b, psi'' = yaw_gain (u_s' + u_s tan(phi_b) phi_b') / c_b.
/// On any state and input indexed by [] (Eigen vectors, or arrays of SIMD lanes in the
/// batched trial) and any Scalar (double, an AutoDiffScalar for the Jacobian, a batch of
/// doubles), written once.
template <typename Scalar, typename StateVector, typename InputVector, typename Rates>
void bikebot_rates(const BikebotConstants& c, const StateVector& x, const InputVector& w,
                   Rates& derivative) {
  const Scalar& phi_b = x[0];
  const Scalar& phi_h = x[1];
  const Scalar& rate_b = x[2];
  const Scalar& rate_h = x[3];
  const Scalar& steer = w[0];       // u_s = tan(delta)
  const Scalar& steer_rate = w[1];  // u_s'
  const Scalar& hip = w[2];

  const LaneSinCos<Scalar> lower = bikebot_sincos<Scalar>(phi_b);
  const LaneSinCos<Scalar> absolute = bikebot_sincos<Scalar>(Scalar(phi_b + phi_h));
  const LaneSinCos<Scalar> relative = bikebot_sincos<Scalar>(phi_h);
  const Scalar &sb = lower.sin, &cb = lower.cos;
  const Scalar &sbh = absolute.sin, &cbh = absolute.cos;
  const Scalar &sh = relative.sin, &ch = relative.cos;

  // (1) and (2) with v' = 0.
  const Scalar yaw_rate = c.yaw_gain * steer / cb;
  const Scalar yaw_acceleration = c.yaw_gain * (steer_rate + steer * (sb / cb) * rate_b) / cb;

  // Lateral offsets y of G and of the upper body's CoG H from the line of the contacts (in
  // the yaw frame), and their derivatives dy/dq.
  const Scalar y_h = c.hs * sb + c.hh * sbh;
  const Scalar dyg_db = c.hb * cb;
  const Scalar dyh_db = c.hs * cb + c.hh * cbh;
  const Scalar dyh_dh = c.hh * cbh;

  // The Lagrangian double pendulum: mass matrix and velocity products (relative coordinate
  // phi_h: the coupling is through cos(phi_h)).
  const Scalar m22 = c.mh * c.hh * c.hh + c.Jh;
  const Scalar m12 = m22 + c.mh * c.hs * c.hh * ch;
  const Scalar m11 =
      c.mb * c.hb * c.hb + c.Jb + c.mh * c.hs * c.hs + m22 + 2.0 * c.mh * c.hs * c.hh * ch;
  const Scalar coupling = c.mh * c.hs * c.hh * sh;
  const Scalar velocity1 = -coupling * rate_h * (2.0 * rate_b + rate_h);
  const Scalar velocity2 = coupling * rate_b * rate_b;

  const Scalar yaw1 = yaw_acceleration * (c.mb * c.lb * dyg_db + c.mh * c.ls * dyh_db) +
                      c.speed * yaw_rate * (c.mb * dyg_db + c.mh * dyh_db) -
                      yaw_rate * yaw_rate * (c.mb * c.hb * sb * dyg_db + c.mh * y_h * dyh_db);
  const Scalar yaw2 = yaw_acceleration * c.mh * c.ls * dyh_dh + c.speed * yaw_rate * c.mh * dyh_dh -
                      yaw_rate * yaw_rate * c.mh * y_h * dyh_dh;
  const Scalar gravity1 = -c.gravity * (c.mb * c.hb * sb + c.mh * y_h);
  const Scalar gravity2 = -c.gravity * c.mh * c.hh * sbh;

  const Scalar force1 = c.hip_on_upper_body_only ? hip : Scalar(0.0);
  const Scalar rhs1 = force1 - velocity1 - yaw1 - c.trail_torque * steer - gravity1;
  const Scalar rhs2 = hip - velocity2 - yaw2 - gravity2;
  const Scalar determinant = m11 * m22 - m12 * m12;

  derivative[0] = rate_b;
  derivative[1] = rate_h;
  derivative[2] = (m22 * rhs1 - m12 * rhs2) / determinant;
  derivative[3] = (m11 * rhs2 - m12 * rhs1) / determinant;
}

/// bikebot_rates on Eigen vectors (templated on the scalar for automatic differentiation).
template <typename Scalar>
Eigen::Matrix<Scalar, 4, 1> bikebot_derivative(const BikebotConstants& c,
                                               const Eigen::Matrix<Scalar, 4, 1>& x,
                                               const Eigen::Matrix<Scalar, 3, 1>& w) {
  Eigen::Matrix<Scalar, 4, 1> derivative;
  bikebot_rates<Scalar>(c, x, w, derivative);
  return derivative;
}

/// The Jacobian of bikebot_derivative at (x, w), by automatic differentiation.
struct BikebotJacobian {
  Eigen::Matrix<double, 4, 4> A;  // d f / d q_state
  Eigen::Matrix<double, 4, 3> B;  // d f / d w
};
BikebotJacobian bikebot_jacobian(const BikebotConstants& c, const BikebotState& x,
                                 const BikebotInput& w);

/// Kinetic plus gravitational energy; conserved by the unforced plant at zero speed (no yaw)
/// and zero steering.
double bikebot_energy(const BikebotConstants& c, const BikebotState& x);

}  // namespace bikeofc::core
