#pragma once
// What is simulated: the plant (SDP or BDP), its constants and the modelling conventions
// that the papers leave open (MODEL.md sections 1, 2 and 6). Defaults are MODEL.md's.

#include "bikeofc/core/meijaard_benchmark.hpp"

namespace bikeofc::core {

enum class ModelKind { sdp, bdp };
/// MODEL.md section 6 item 1: C = 2 zeta tau as printed ("literal") or C = 2 zeta I / tau.
enum class DampingConvention { literal, critical };
/// MODEL.md section 1: hip torque as an internal torque [-T, T] or on the upper body [0, T].
enum class HipTorqueForm { internal, upper_body };
/// beta(delta) = w_r delta / W ("linear", [M]) or atan(w_r tan(delta) / W) ("exact").
enum class SlipAngleForm { linear, exact };

/// Stiffness and damping of the two actuated joints (steering and hips), [M] Eq 2 and 5.
struct JointSettings {
  double damping_ratio = 1.0;   // zeta
  double time_constant = 0.33;  // tau [s]; stiffness K = I / tau^2
  DampingConvention damping = DampingConvention::literal;
};

/// Geometry and masses of the steered double pendulum (MODEL.md section 1).
struct SdpGeometry {
  double wheelbase = 1.02;           // W [m]
  double rear_contact_to_cog = 0.3;  // w_r [m]
  double lower_mass = 53.0;          // m1 [kg]: bicycle + 45% of the rider
  double lower_length = 1.1;         // L1 [m]
  double upper_mass = 47.0;          // m2 [kg]: 55% of the rider
  double upper_length = 0.75;        // L2 [m]
  double steer_inertia = 0.8665;     // I_steer [kg m^2]: bicycle 0.1465 + arms 0.72
};

/// The benchmark double pendulum: a Meijaard benchmark bicycle plus the upper body
/// (MODEL.md section 2, tests/reference/bdp_parameters.json).
struct BdpGeometry {
  BenchmarkDesignParameters bicycle = BenchmarkDesignParameters::bdp_default();
  double rear_contact_to_cog = 0.3;  // w_r [m] for the slip angle in the curvature
  double upper_mass = 47.0;          // m2 [kg]
  double lower_length = 1.1;         // L1 [m]: hip height above the ground
  double upper_length = 0.75;        // L2 [m]; l2 = L2/2, I2 = m2 L2^2 / 12
};

struct ModelSpec {
  ModelKind kind = ModelKind::sdp;
  double speed = 4.3;     // v [m/s], forward speed of the plant
  double gravity = 9.81;  // g [m/s^2]; for the BDP, also the benchmark's g
  HipTorqueForm hip_torque = HipTorqueForm::internal;
  SlipAngleForm slip_angle = SlipAngleForm::linear;
  JointSettings joints;
  SdpGeometry sdp;
  BdpGeometry bdp;
};

const char* to_string(ModelKind kind);
const char* to_string(DampingConvention convention);
const char* to_string(HipTorqueForm form);
const char* to_string(SlipAngleForm form);

}  // namespace bikeofc::core
