#pragma once
// The spectral radius of a loop matrix, with the balancing that graded delay-line matrices need.

#include <Eigen/Core>

namespace bikeofc::core {

/// Spectral radius of a square matrix (Eigen's real Schur based EigenSolver, after
/// Parlett-Reinsch balancing).
double spectral_radius(const Eigen::MatrixXd& matrix);

}  // namespace bikeofc::core
