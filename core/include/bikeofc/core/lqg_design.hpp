#pragma once
// The controller of [M] (MODEL.md section 3): internal model, LQR gain and Kalman gain.

#include <Eigen/Core>

#include "bikeofc/core/point_spec.hpp"

namespace bikeofc::core {

using StateMatrix = Eigen::Matrix<double, 6, 6>;
using InputMatrix = Eigen::Matrix<double, 6, 2>;
using GainMatrix = Eigen::Matrix<double, 2, 6>;
using StateVector = Eigen::Matrix<double, 6, 1>;

struct LqgDesign {
  StateMatrix A;            // internal model dOmega/dx at the model speed
  InputMatrix B;            // dOmega/du
  StateMatrix Ah;           // expm(A h)
  InputMatrix Bh;           // (integral_0^h expm(A s) ds) B
  StateMatrix Sigma_h;      // learned motor noise covariance per interval
  StateMatrix Psi_h;        // learned sensor noise covariance per interval
  StateMatrix Q;            // state cost
  Eigen::Matrix2d R;        // effort cost
  StateMatrix P;            // LQR DARE solution
  GainMatrix lqr_gain;      // M = (R + Bh^T P Bh)^-1 Bh^T P Ah; u = -M xhat
  StateMatrix S;            // Kalman DARE solution (prediction error covariance)
  StateMatrix kalman_gain;  // L (predictor form) or S C^T (C S C^T + Psi_h)^-1 (current form)
  double lqr_residual;      // relative DARE residuals
  double kalman_residual;
};

/// @throws std::runtime_error if a DARE has no stabilising solution.
LqgDesign design_lqg(const PointSpec& spec);

}  // namespace bikeofc::core
