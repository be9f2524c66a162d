#include "sdp_model.hpp"

namespace bikeofc::core {

double joint_damping(const JointSettings& joints, double inertia) {
  // [M] prints C = 2 zeta tau; the physically critical value in Eq 2's units is 2 zeta I / tau.
  if (joints.damping == DampingConvention::literal) {
    return 2.0 * joints.damping_ratio * joints.time_constant;
  }
  return 2.0 * joints.damping_ratio * inertia / joints.time_constant;
}

SdpConstants sdp_constants(const ModelSpec& model, double speed) {
  const SdpGeometry& g = model.sdp;
  SdpConstants c{};
  c.gravity = model.gravity;
  c.speed = speed;
  c.wheelbase = g.wheelbase;
  c.rear_contact_to_cog = g.rear_contact_to_cog;
  const double m1 = g.lower_mass, L1 = g.lower_length, l1 = L1 / 2.0;
  const double m2 = g.upper_mass, l2 = g.upper_length / 2.0;
  c.cog = {m1, l1, L1, m2, l2};
  const double I1 = m1 * L1 * L1 / 12.0;
  const double I2 = m2 * g.upper_length * g.upper_length / 12.0;
  c.d1 = m1 * l1 + m2 * L1;
  c.d2 = m2 * l2;
  c.d3 = m1 * l1 * l1 + m2 * L1 * L1 + I1;
  c.d4 = m2 * L1 * l2;
  c.d5 = m2 * l2 * l2 + I2;
  c.f1 = c.d1 * model.gravity;
  c.f2 = c.d2 * model.gravity;
  const double tau_squared = model.joints.time_constant * model.joints.time_constant;
  c.steer_inertia = g.steer_inertia;
  c.steer_stiffness = g.steer_inertia / tau_squared;
  c.steer_damping = joint_damping(model.joints, g.steer_inertia);
  // The hip joint acts on the upper body about the hip: its inertia there is d5.
  c.hip_stiffness = c.d5 / tau_squared;
  c.hip_damping = joint_damping(model.joints, c.d5);
  c.hip_torque = model.hip_torque;
  c.slip_angle = model.slip_angle;
  return c;
}

double sdp_energy(const SdpConstants& c, const Eigen::Matrix<double, 6, 1>& x) {
  const double delta = x(0), phi1 = x(1), phi2 = x(2);
  const double delta_rate = x(3), phi1_rate = x(4), phi2_rate = x(5);
  const double kinetic = 0.5 * c.steer_inertia * delta_rate * delta_rate +
                         0.5 * (c.d3 * phi1_rate * phi1_rate +
                                2.0 * c.d4 * std::cos(phi1 - phi2) * phi1_rate * phi2_rate +
                                c.d5 * phi2_rate * phi2_rate);
  const double gravitational = c.f1 * std::cos(phi1) + c.f2 * std::cos(phi2);
  const double springs = 0.5 * c.steer_stiffness * delta * delta +
                         0.5 * c.hip_stiffness * (phi1 - phi2) * (phi1 - phi2);
  return kinetic + gravitational + springs;
}

}  // namespace bikeofc::core
