#include "bdp_model.hpp"

#include <Eigen/LU>
#include <cmath>

#include "lanes/lane_math.hpp"
#include "sdp_model.hpp"

namespace bikeofc::core {
namespace {

// [MP] orders q = [phi, delta]; the BDP orders [delta, phi1, phi2].
Eigen::Matrix2d reorder_to_delta_phi(const Eigen::Matrix2d& phi_delta) {
  Eigen::Matrix2d out;
  out << phi_delta(1, 1), phi_delta(1, 0), phi_delta(0, 1), phi_delta(0, 0);
  return out;
}

}  // namespace

BdpMatrices bdp_matrices(const ModelSpec& model, double speed) {
  const BdpGeometry& geometry = model.bdp;
  BenchmarkDesignParameters bicycle = geometry.bicycle;
  bicycle.g = model.gravity;
  const BenchmarkMatrices benchmark = benchmark_matrices(bicycle);
  const Eigen::Matrix2d M0 = reorder_to_delta_phi(benchmark.M);
  const Eigen::Matrix2d C0 = speed * reorder_to_delta_phi(benchmark.C1);
  const Eigen::Matrix2d K0 = model.gravity * reorder_to_delta_phi(benchmark.K0) +
                             speed * speed * reorder_to_delta_phi(benchmark.K2);

  const double m2 = geometry.upper_mass, L1 = geometry.lower_length;
  const double l2 = geometry.upper_length / 2.0;
  const double I2 = m2 * geometry.upper_length * geometry.upper_length / 12.0;

  BdpMatrices out;
  out.M.setZero();
  out.C.setZero();
  out.K.setZero();
  out.M.topLeftCorner<2, 2>() = M0;
  out.C.topLeftCorner<2, 2>() = C0;
  out.K.topLeftCorner<2, 2>() = K0;
  // The upper body as a second pendulum rod on the rear frame (MODEL.md section 2); the
  // gravity terms are negative as in [MP]'s K0 ([M] prints +m2 L1 g, a lost minus).
  out.M(1, 1) += m2 * L1 * L1;
  out.M(1, 2) += m2 * L1 * l2;
  out.M(2, 1) += m2 * L1 * l2;
  out.M(2, 2) += m2 * l2 * l2 + I2;
  out.K(1, 1) -= m2 * L1 * model.gravity;
  out.K(2, 2) -= m2 * l2 * model.gravity;

  // Joints: steering stiffness and damping about the steer axis, hip spring and damper
  // between the lower and upper bodies, with inertias M(delta, delta) and d5.
  const double tau_squared = model.joints.time_constant * model.joints.time_constant;
  const double steer_inertia = out.M(0, 0);
  const double hip_inertia = m2 * l2 * l2 + I2;
  out.K(0, 0) += steer_inertia / tau_squared;
  out.C(0, 0) += joint_damping(model.joints, steer_inertia);
  const double hip_stiffness = hip_inertia / tau_squared;
  const double hip_damping = joint_damping(model.joints, hip_inertia);
  const Eigen::Matrix2d relative{{1.0, -1.0}, {-1.0, 1.0}};
  out.K.bottomRightCorner<2, 2>() += hip_stiffness * relative;
  out.C.bottomRightCorner<2, 2>() += hip_damping * relative;

  out.F.setZero();
  out.F(0, 0) = 1.0;
  if (model.hip_torque == HipTorqueForm::internal) out.F(1, 1) = -1.0;
  out.F(2, 1) = 1.0;
  return out;
}

LinearStateSpace bdp_state_space(const ModelSpec& model, double speed) {
  const BdpMatrices m = bdp_matrices(model, speed);
  const Eigen::PartialPivLU<Eigen::Matrix3d> mass(m.M);
  LinearStateSpace out;
  out.A.setZero();
  out.A.topRightCorner<3, 3>().setIdentity();
  out.A.bottomLeftCorner<3, 3>() = -mass.solve(m.K);
  out.A.bottomRightCorner<3, 3>() = -mass.solve(m.C);
  out.B.setZero();
  out.B.bottomRows<3>() = mass.solve(m.F);
  return out;
}

BdpLowerBody bdp_lower_body(const BdpGeometry& geometry) {
  const BenchmarkDesignParameters& p = geometry.bicycle;
  const double mass = p.mR + p.mB + p.mH + p.mF;
  // [MP] z points down: the wheels' centres are at -rR and -rF.
  const double z = (-p.mR * p.rR + p.mB * p.zB + p.mH * p.zH - p.mF * p.rF) / mass;
  return {mass, -z};
}

}  // namespace bikeofc::core
