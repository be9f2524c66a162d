#pragma once
// The nonlinear steered double pendulum (SDP) of [M] (MODEL.md section 1).
// State x = [delta, phi1, phi2, delta', phi1', phi2'], input z = [T_delta, T_phi].

#include <Eigen/Core>
#include <cmath>

#include "bikeofc/core/model_spec.hpp"
#include "combined_cog.hpp"
#include "lanes/lane_math.hpp"

namespace bikeofc::core {

/// The constants of the equations of motion, derived once from a ModelSpec.
/// A plain struct so that tests can switch terms off (e.g. stiffness and damping for the
/// energy-conservation check).
struct SdpConstants {
  double gravity, speed, wheelbase, rear_contact_to_cog;
  CombinedCog cog;
  double d1, d2, d3, d4, d5;  // [M]: d1 = m1 l1 + m2 L1, d2 = m2 l2, d3 = m1 l1^2 + m2 L1^2 + I1,
                              //      d4 = m2 L1 l2, d5 = m2 l2^2 + I2
  double f1, f2;              // d1 g, d2 g
  double steer_inertia, steer_stiffness, steer_damping;
  double hip_stiffness, hip_damping;
  HipTorqueForm hip_torque;
  SlipAngleForm slip_angle;
};

/// @param speed the forward speed to use (the plant's, or the internal model's).
SdpConstants sdp_constants(const ModelSpec& model, double speed);

/// Joint damping coefficient by MODEL.md section 6 item 1.
double joint_damping(const JointSettings& joints, double inertia);

/// tan x: the product's own (lane_math.hpp) on lane types, std::tan (by ADL) on others such
/// as the AutoDiffScalar of the linearisation.
template <typename Scalar>
Scalar sdp_tan(const Scalar& x) {
  if constexpr (is_lane_type<Scalar>) {
    return lane_tan(x);
  } else {
    using std::tan;
    return tan(x);
  }
}

/// beta(delta) from delta and tan(delta) ([M]'s linear form, or the exact one).
template <typename Scalar>
Scalar sdp_slip_angle(const SdpConstants& c, const Scalar& delta, const Scalar& tan_delta) {
  if (c.slip_angle == SlipAngleForm::linear)
    return Scalar(c.rear_contact_to_cog * delta / c.wheelbase);
  const Scalar lateral = c.rear_contact_to_cog * tan_delta;
  if constexpr (is_lane_type<Scalar>) {
    return lane_atan2(lateral, Scalar(c.wheelbase));
  } else {
    using std::atan2;
    // Expressions are materialised as Scalar for automatic differentiation; atan2 with W > 0
    // is atan(w_r tan(delta) / W), and unlike atan it exists for Eigen's AutoDiffScalar.
    return atan2(lateral, Scalar(c.wheelbase));
  }
}

/// beta(delta): the slip angle at the combined CoG.
template <typename Scalar>
Scalar sdp_slip_angle(const SdpConstants& c, const Scalar& delta) {
  return sdp_slip_angle(c, delta, sdp_tan(delta));
}

/// kappa(delta) = tan(delta) cos(beta(delta)) / W: path curvature [1/m].
inline double sdp_curvature(const SdpConstants& c, double delta) {
  const double tan_delta = lane_tan(delta);
  return tan_delta * lane_cos(sdp_slip_angle(c, delta, tan_delta)) / c.wheelbase;
}

/// The trigonometric values of one state that the equations of motion, the curvature and the
/// CoG lean angle all use: computed once per state, so that the trial loop can reuse those
/// of the state at the end of an interval for the first stage of the next (the values are
/// the same calls on the same inputs, so results are bit-identical either way).
template <typename Scalar>
struct SdpTrig {
  Scalar sin1, cos1, sin2, cos2;  // of phi1 and phi2
  Scalar cos_slip;                // cos(beta(delta))
  Scalar tan_delta;
};

/// The trigonometric values of the angles delta, phi1, phi2: the product's own functions on
/// lane types (double and batches of doubles, lane_math.hpp; docs/ARCHITECTURE.md, "Bit identity",
/// rule 3), std's (by ADL) on others.
template <typename Scalar>
SdpTrig<Scalar> sdp_trig_of_angles(const SdpConstants& c, const Scalar& delta, const Scalar& phi1,
                                   const Scalar& phi2) {
  const Scalar tan_delta = sdp_tan(delta);
  const Scalar slip = sdp_slip_angle(c, delta, tan_delta);
  if constexpr (is_lane_type<Scalar>) {
    const LaneSinCos<Scalar> lower = lane_sincos(phi1);
    const LaneSinCos<Scalar> upper = lane_sincos(phi2);
    return {lower.sin, lower.cos, upper.sin, upper.cos, lane_cos(slip), tan_delta};
  } else {
    using std::cos;
    using std::sin;
    return {sin(phi1), cos(phi1), sin(phi2), cos(phi2), cos(slip), tan_delta};
  }
}

template <typename Scalar>
SdpTrig<Scalar> sdp_trig(const SdpConstants& c, const Eigen::Matrix<Scalar, 6, 1>& x) {
  return sdp_trig_of_angles<Scalar>(c, x(0), x(1), x(2));
}

/// kappa from the state's trigonometric values (the same as sdp_curvature(c, delta)).
template <typename V>
V sdp_curvature(const SdpConstants& c, const SdpTrig<V>& trig) {
  return trig.tan_delta * trig.cos_slip / c.wheelbase;
}

/// x' = Omega(x, z): the Lagrangian equations of a double compound pendulum on a base with
/// the steering-induced lateral acceleration alpha(delta) = v^2 cos(beta) tan(delta) / W.
/// On any state and input indexed by [] (Eigen vectors, or arrays of SIMD lanes in the
/// batched trial) and any Scalar (double, an AutoDiffScalar for the Jacobian, a batch of
/// doubles), written once. `trig` must be sdp_trig(c, x).
template <typename Scalar, typename StateVector, typename InputVector>
void sdp_rates(const SdpConstants& c, const StateVector& x, const InputVector& z,
               const SdpTrig<Scalar>& trig, StateVector& derivative) {
  const Scalar& delta = x[0];
  const Scalar& phi1 = x[1];
  const Scalar& phi2 = x[2];
  const Scalar& delta_rate = x[3];
  const Scalar& phi1_rate = x[4];
  const Scalar& phi2_rate = x[5];

  const Scalar& sin1 = trig.sin1;
  const Scalar& cos1 = trig.cos1;
  const Scalar& sin2 = trig.sin2;
  const Scalar& cos2 = trig.cos2;
  // sin and cos of phi1 - phi2 from the four above: two trigonometric calls fewer per step.
  const Scalar sin12 = sin1 * cos2 - cos1 * sin2;
  const Scalar cos12 = cos1 * cos2 + sin1 * sin2;
  const Scalar alpha = c.speed * c.speed * trig.cos_slip * trig.tan_delta / c.wheelbase;

  // Hip torque: internal (equal and opposite on both bodies) or on the upper body only.
  const Scalar hip_on_lower = c.hip_torque == HipTorqueForm::internal ? Scalar(-z[1]) : Scalar(0.0);
  const Scalar& hip_on_upper = z[1];
  const Scalar hip_spring =
      c.hip_stiffness * (phi1 - phi2) + c.hip_damping * (phi1_rate - phi2_rate);

  // [M] Eq 3 (with the minus sign the PDF lost restored), solved for phi1'' and phi2''.
  const Scalar rhs1 = hip_on_lower - c.d4 * sin12 * phi2_rate * phi2_rate + c.f1 * sin1 -
                      c.d1 * cos1 * alpha - hip_spring;
  const Scalar rhs2 = hip_on_upper + c.d4 * sin12 * phi1_rate * phi1_rate + c.f2 * sin2 -
                      c.d2 * cos2 * alpha + hip_spring;
  const Scalar m12 = c.d4 * cos12;
  const Scalar determinant = c.d3 * c.d5 - m12 * m12;

  derivative[0] = delta_rate;
  derivative[1] = phi1_rate;
  derivative[2] = phi2_rate;
  derivative[3] =
      (z[0] - c.steer_damping * delta_rate - c.steer_stiffness * delta) / c.steer_inertia;
  derivative[4] = (c.d5 * rhs1 - m12 * rhs2) / determinant;
  derivative[5] = (c.d3 * rhs2 - m12 * rhs1) / determinant;
}

template <typename Scalar>
Eigen::Matrix<Scalar, 6, 1> sdp_derivative(const SdpConstants& c,
                                           const Eigen::Matrix<Scalar, 6, 1>& x,
                                           const Eigen::Matrix<Scalar, 2, 1>& z,
                                           const SdpTrig<Scalar>& trig) {
  Eigen::Matrix<Scalar, 6, 1> derivative;
  sdp_rates<Scalar>(c, x, z, trig, derivative);
  return derivative;
}

template <typename Scalar>
Eigen::Matrix<Scalar, 6, 1> sdp_derivative(const SdpConstants& c,
                                           const Eigen::Matrix<Scalar, 6, 1>& x,
                                           const Eigen::Matrix<Scalar, 2, 1>& z) {
  return sdp_derivative<Scalar>(c, x, z, sdp_trig<Scalar>(c, x));
}

/// Total mechanical energy of the unforced pendulum (kinetic + gravitational + joint springs);
/// conserved when damping, inputs and the base acceleration (speed 0) are removed.
double sdp_energy(const SdpConstants& c, const Eigen::Matrix<double, 6, 1>& x);

}  // namespace bikeofc::core
