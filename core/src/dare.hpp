#pragma once
// The discrete algebraic Riccati equation (DARE), for the LQR and the Kalman gains.

#include <Eigen/Core>

namespace bikeofc::core {

struct DareSolution {
  Eigen::MatrixXd X;         // the stabilising solution, symmetric
  double relative_residual;  // dare_relative_residual(A, B, Q, R, X)
  int iterations;            // doubling iterations + accepted Newton refinement steps
};

/// Solves X = A^T X A - A^T X B (R + B^T X B)^-1 B^T X A + Q for the stabilising X
/// (spectral radius of A - B (R + B^T X B)^-1 B^T X A below 1) by the structured doubling
/// algorithm, refined by Newton (Hewer) steps that are kept only while they lower the residual.
/// A may be singular or unstable; Q need not be definite (Q symmetric positive semidefinite
/// guarantees existence for stabilisable (A, B) and detectable (A, Q) on the unit circle).
/// For the Kalman filter call it with (A^T, C^T, process noise, measurement noise).
/// Preconditions: A n x n, B n x m, Q n x n symmetric, R m x m symmetric positive definite,
/// all finite; n, m >= 1.
/// @throws std::invalid_argument if dimensions mismatch, an entry is not finite, Q or R is not
///         symmetric (to 100 eps relative), or R is not positive definite (singular R, such as
///         R = 0, is refused rather than solved); the message names the argument.
/// @throws std::runtime_error if no stabilising solution is found ((A, B) not stabilisable
///         or (A, Q) not detectable on the unit circle): the doubling breaks down or the
///         result is not finite or not stabilising.
DareSolution solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// ||A^T X A - X - A^T X B (R + B^T X B)^-1 B^T X A + Q||_F / max(1, ||X||_F).
double dare_relative_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                              const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                              const Eigen::MatrixXd& X);

}  // namespace bikeofc::core
