#pragma once
// Exact zero-order-hold discretisation of x' = A x + B u + w over one control interval h
// (MODEL.md section 3), by augmented-matrix exponentials (A need not be invertible).

#include <Eigen/Core>

namespace bikeofc::core {

struct DiscretisedSystem {
  Eigen::MatrixXd Ah;  // expm(A h): state transition over one control interval
  Eigen::MatrixXd Bh;  // (integral_0^h expm(A s) ds) B: effect of an input held over h
  Eigen::MatrixXd Wh;  // integral_0^h expm(A s) G expm(A^T s) ds: Van Loan noise integral
};

/// Ah = expm(A h), Bh from one exponential of [[A, B], [0, 0]] h, and Wh (symmetrised) by
/// Van Loan's method, Wh = F22^T F12 from expm([[-A, G], [0, A^T]] h) = [[., F12], [0, F22]].
/// No inverse of A is formed, so singular A (integrators) is fine.
/// @param A  n x n continuous-time state matrix.
/// @param B  n x m input matrix.
/// @param G  n x n continuous noise intensity in state space (for [M]: B Phi B^T), symmetric.
/// @param h  the control interval, seconds.
/// @throws std::invalid_argument on mismatched dimensions, non-finite entries, or h not a
///         finite positive number.
DiscretisedSystem discretise(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& G, double h);

}  // namespace bikeofc::core
