// The LQG controller of [M] (MODEL.md section 3).

#include "bikeofc/core/lqg_design.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "dare.hpp"
#include "discretisation.hpp"
#include "linearisation.hpp"

namespace bikeofc::core {
namespace {

StateMatrix state_cost(const CostWeights& cost) {
  // Qa penalises steering, the combined CoG lean angle (a phi1 + b phi2)^2 and the upper
  // body's lean; the same block weighs the velocities.
  Eigen::Matrix3d Qa = Eigen::Matrix3d::Zero();
  const double a = cost.cog_lower, b = cost.cog_upper;
  Qa(0, 0) = cost.steer;
  Qa(1, 1) = a * a;
  Qa(1, 2) = a * b;
  Qa(2, 1) = a * b;
  Qa(2, 2) = b * b + cost.upper_body;
  StateMatrix Q = StateMatrix::Zero();
  Q.topLeftCorner<3, 3>() = Qa;
  Q.bottomRightCorner<3, 3>() = Qa;
  return Q;
}

}  // namespace

LqgDesign design_lqg(const PointSpec& spec) {
  const double h = spec.trial.control_interval();
  const ControllerSpec& controller = spec.controller;
  const OfcController& ofc = controller.ofc();
  LqgDesign d;
  // The internal model runs at the speed the controller believes in ([M] study 3).
  const LinearStateSpace model =
      linearise(spec.model, controller.speed_fraction * spec.model.speed);
  d.A = model.A;
  d.B = model.B;

  Eigen::Matrix2d Phi = Eigen::Matrix2d::Zero();
  Phi(0, 0) = controller.noise.steer;
  Phi(1, 1) = controller.noise.hip;
  const StateMatrix motor_intensity = d.B * Phi * d.B.transpose();
  const DiscretisedSystem discrete = discretise(d.A, d.B, motor_intensity, h);
  d.Ah = discrete.Ah;
  d.Bh = discrete.Bh;

  // Learned noise covariances per interval (MODEL.md section 3 and section 6 item 4).
  d.Sigma_h = ofc.motor_fraction * discrete.Wh;
  const double sensor_variance = controller.noise_model == NoiseModel::paper
                                     ? h * controller.noise.sensor
                                     : controller.noise.sensor / h;
  d.Psi_h = ofc.sensor_fraction * sensor_variance * StateMatrix::Identity();

  d.Q = state_cost(ofc.cost);
  d.R = Eigen::Vector2d(ofc.cost.effort_steer, ofc.cost.effort_hip).asDiagonal();

  const DareSolution lqr = solve_dare(d.Ah, d.Bh, d.Q, d.R);
  d.P = lqr.X;
  d.lqr_residual = lqr.relative_residual;
  const Eigen::Matrix2d effort = d.R + d.Bh.transpose() * d.P * d.Bh;
  d.lqr_gain = effort.llt().solve(d.Bh.transpose() * d.P * d.Ah);

  // The estimator is the dual problem: the DARE for (Ah^T, C^T, Sigma_h, Psi_h), C = I.
  const StateMatrix identity = StateMatrix::Identity();
  const DareSolution kalman = solve_dare(d.Ah.transpose(), identity, d.Sigma_h, d.Psi_h);
  d.S = kalman.X;
  d.kalman_residual = kalman.relative_residual;
  // Gains K = X Y^-1 with Y symmetric are computed as (Y^-1 X^T)^T = (Y \ S)^T.
  const StateMatrix innovation = d.S + d.Psi_h;
  const StateMatrix current_gain = innovation.llt().solve(d.S).transpose();  // S (S + Psi)^-1
  d.kalman_gain =
      ofc.kalman_form == KalmanForm::predictor ? StateMatrix(d.Ah * current_gain) : current_gain;
  return d;
}

}  // namespace bikeofc::core
