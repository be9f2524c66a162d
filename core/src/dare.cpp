// Discrete algebraic Riccati equation: structured doubling, then Newton refinement.
//
// References: W.-W. Lin, S.-F. Xu, "Convergence analysis of structure-preserving doubling
// algorithms for Riccati-type matrix equations", SIAM J. Matrix Anal. Appl. 28 (2006);
// G. Hewer, "An iterative technique for the computation of the steady state gains for the
// discrete optimal regulator", IEEE Trans. Automatic Control 16 (1971).

#include "dare.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <string>

#include "bikeofc/core/check.hpp"
#include "matrix_shape.hpp"

namespace bikeofc::core {
namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXcd;

constexpr int kMaxDoublingIterations = 100;
constexpr int kMaxNewtonSteps = 8;
// SDA converges quadratically, so stopping at a relative change of a few eps costs at most
// one extra iteration; Newton then removes what is left.
constexpr double kDoublingTolerance = 1e-15;

MatrixXd symmetric_part(const MatrixXd& M) { return 0.5 * (M + M.transpose()); }

void require_finite(const MatrixXd& M, const char* name) {
  if (!M.allFinite()) {
    throw std::invalid_argument(std::string("solve_dare: ") + name + " has a non-finite entry");
  }
}

// Symmetry up to rounding of the caller's arithmetic: the tolerance is relative so that
// Q = 1e6 I and Q = 1e-6 I are judged alike.
void require_symmetric(const MatrixXd& M, const char* name) {
  const double asymmetry = (M - M.transpose()).norm();
  const double tolerance = 100.0 * std::numeric_limits<double>::epsilon() * M.norm();
  if (!(asymmetry <= tolerance)) {
    throw std::invalid_argument(std::string("solve_dare: ") + name + " is not symmetric (||" +
                                name + " - " + name + "^T||_F = " + std::to_string(asymmetry) +
                                ")");
  }
}

void validate(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  // Dimensions are the caller's invariant (its matrices have fixed shapes); the values are
  // what may be wrong with a problem, and are reported as invalid_argument below.
  BIKEOFC_CHECK(A.rows() != 0 && A.rows() == A.cols(),
                "solve_dare: A is " + matrix_shape(A) + ": must be square, n >= 1");
  const Eigen::Index n = A.rows();
  BIKEOFC_CHECK(B.rows() == n && B.cols() != 0,
                "solve_dare: B is " + matrix_shape(B) + ": must be " + std::to_string(n) +
                    "xm with m >= 1 (A is " + matrix_shape(A) + ")");
  const Eigen::Index m = B.cols();
  BIKEOFC_CHECK(Q.rows() == n && Q.cols() == n,
                "solve_dare: Q is " + matrix_shape(Q) + ": must be " + matrix_shape(A) + " like A");
  BIKEOFC_CHECK(R.rows() == m && R.cols() == m,
                "solve_dare: R is " + matrix_shape(R) + ": must be " + std::to_string(m) + "x" +
                    std::to_string(m) + " (B has m = " + std::to_string(m) + " columns)");
  require_finite(A, "A");
  require_finite(B, "B");
  require_finite(Q, "Q");
  require_finite(R, "R");
  require_symmetric(Q, "Q");
  require_symmetric(R, "R");
  // LLT fails exactly when a pivot is not positive, so R = 0, semidefinite and indefinite R
  // are all refused here rather than producing a wrong X later.
  Eigen::LLT<MatrixXd> llt(symmetric_part(R));
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument(
        "solve_dare: R is not positive definite (its Cholesky factorisation failed)");
  }
}

// K = (R + B^T X B)^-1 B^T X A, the optimal feedback for the cost-to-go X.
MatrixXd feedback_gain(const MatrixXd& A, const MatrixXd& B, const MatrixXd& R, const MatrixXd& X) {
  const MatrixXd XB = X * B;
  const MatrixXd S = symmetric_part(R + B.transpose() * XB);
  return S.partialPivLu().solve(XB.transpose() * A);
}

// Residual of the DARE, Res(X) = A^T X A - X - A^T X B (R + B^T X B)^-1 B^T X A + Q.
MatrixXd riccati_residual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                          const MatrixXd& R, const MatrixXd& X) {
  const MatrixXd XA = X * A;
  const MatrixXd BtXA = B.transpose() * XA;
  const MatrixXd S = symmetric_part(R + B.transpose() * X * B);
  const MatrixXd correction = BtXA.transpose() * S.partialPivLu().solve(BtXA);
  return A.transpose() * XA - X - correction + Q;
}

double relative_norm(const MatrixXd& residual, const MatrixXd& X) {
  return residual.norm() / std::max(1.0, X.norm());
}

// Eigenvalues from the diagonal of the complex Schur form, the factorisation solve_stein
// uses anyway. (Not core::spectral_radius, which balances first and can throw; the names
// differ so that a unity batch holding both files compiles.)
double schur_spectral_radius(const MatrixXd& M) {
  const Eigen::ComplexSchur<MatrixXd> schur(M, /*computeU=*/false);
  if (schur.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return schur.matrixT().diagonal().cwiseAbs().maxCoeff();
}

// Solves the Stein equation E = F^T E F + C (C symmetric, spectral radius of F below 1) by
// the complex Schur form F = U T U^*: with Y = U^* E U it becomes Y = T^* Y T + U^* C U, and
// since T is upper triangular, column j of Y solves the lower-triangular system
// (I - T_jj T^*) Y_j = (U^* C U)_j + T^* sum_{l<j} Y_l T_lj. O(n^3), unlike the O(n^6)
// Kronecker form, which matters for the 100-state DAREX case.
MatrixXd solve_stein(const MatrixXd& F, const MatrixXd& C) {
  const Eigen::Index n = F.rows();
  const Eigen::ComplexSchur<MatrixXd> schur(F);
  if (schur.info() != Eigen::Success) {
    throw std::runtime_error("solve_dare: Schur decomposition of the closed loop failed");
  }
  const MatrixXcd& U = schur.matrixU();
  const MatrixXcd& T = schur.matrixT();
  const MatrixXcd Tadj = T.adjoint();
  const MatrixXcd Ct = U.adjoint() * C.cast<std::complex<double>>() * U;
  MatrixXcd Y = MatrixXcd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    VectorXcd rhs = Ct.col(j);
    if (j > 0) {
      rhs += Tadj * (Y.leftCols(j) * T.col(j).head(j));
    }
    const MatrixXcd lhs = MatrixXcd::Identity(n, n) - T(j, j) * Tadj;
    Y.col(j) = lhs.triangularView<Eigen::Lower>().solve(rhs);
  }
  return symmetric_part((U * Y * U.adjoint()).real());
}

struct DoublingResult {
  MatrixXd X;
  int iterations;
};

// Structured doubling for the DARE: A_0 = A, G_0 = B R^-1 B^T, H_0 = Q, and with
// W = I + G_k H_k,
//   A_{k+1} = A_k W^-1 A_k, G_{k+1} = G_k + A_k W^-1 G_k A_k^T,
//   H_{k+1} = H_k + A_k^T H_k W^-1 A_k,
// H_k -> X quadratically when the stabilising solution exists.
DoublingResult structured_doubling(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                                   const MatrixXd& R) {
  const Eigen::Index n = A.rows();
  // G_0 = (L^-1 B^T)^T (L^-1 B^T) with R = L L^T: symmetric positive semidefinite by
  // construction, without forming R^-1.
  const Eigen::LLT<MatrixXd> llt(symmetric_part(R));
  const MatrixXd LinvBt = llt.matrixL().solve(B.transpose());
  MatrixXd Ak = A;
  MatrixXd Gk = LinvBt.transpose() * LinvBt;
  MatrixXd Hk = symmetric_part(Q);
  const MatrixXd identity = MatrixXd::Identity(n, n);
  MatrixXd rhs(n, 2 * n);
  int iteration = 0;
  while (iteration < kMaxDoublingIterations) {
    ++iteration;
    const Eigen::PartialPivLU<MatrixXd> W(identity + Gk * Hk);
    // One factorisation, two solves: [W^-1 A_k, W^-1 G_k].
    rhs << Ak, Gk;
    const MatrixXd solved = W.solve(rhs);
    const auto WinvA = solved.leftCols(n);
    const auto WinvG = solved.rightCols(n);
    const MatrixXd Hnext = symmetric_part(Hk + Ak.transpose() * (Hk * WinvA));
    const MatrixXd Gnext = symmetric_part(Gk + Ak * WinvG * Ak.transpose());
    const MatrixXd Anext = Ak * WinvA;
    if (!Hnext.allFinite() || !Gnext.allFinite() || !Anext.allFinite()) {
      throw std::runtime_error(
          "solve_dare: structured doubling broke down (I + G H singular): no stabilising "
          "solution found");
    }
    const double change = (Hnext - Hk).norm();
    Ak = Anext;
    Gk = Gnext;
    Hk = Hnext;
    if (change <= kDoublingTolerance * Hk.norm()) break;
  }
  return {Hk, iteration};
}

}  // namespace

DareSolution solve_dare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                        const MatrixXd& R) {
  validate(A, B, Q, R);
  const MatrixXd Qs = symmetric_part(Q);
  const MatrixXd Rs = symmetric_part(R);

  DoublingResult doubling = structured_doubling(A, B, Qs, Rs);
  MatrixXd X = doubling.X;
  int iterations = doubling.iterations;

  // Newton (Hewer) refinement in defect-correction form: the Newton step for Res(X) = 0 is
  // X + E with E = Ac^T E Ac + Res(X), Ac = A - B K(X). Solving for the correction rather than
  // for the new X keeps the small residual from drowning in the rounding of the large terms.
  MatrixXd residual = riccati_residual(A, B, Qs, Rs, X);
  double residual_norm = relative_norm(residual, X);
  // Below eps the residual is rounding noise and further steps buy nothing.
  const double rounding_level = std::numeric_limits<double>::epsilon();
  for (int step = 0; step < kMaxNewtonSteps && residual_norm > rounding_level; ++step) {
    const MatrixXd Ac = A - B * feedback_gain(A, B, Rs, X);
    if (!(schur_spectral_radius(Ac) < 1.0)) break;  // Newton needs a stabilising iterate
    const MatrixXd candidate = symmetric_part(X + solve_stein(Ac, symmetric_part(residual)));
    if (!candidate.allFinite()) break;
    const MatrixXd candidate_residual = riccati_residual(A, B, Qs, Rs, candidate);
    const double candidate_norm = relative_norm(candidate_residual, candidate);
    // Kept only while it helps: near rounding level a step can make things slightly worse.
    if (!(candidate_norm < residual_norm)) break;
    X = candidate;
    residual = candidate_residual;
    residual_norm = candidate_norm;
    ++iterations;
  }

  if (!X.allFinite()) {
    throw std::runtime_error("solve_dare: the solution is not finite");
  }
  const double closed_loop_radius = schur_spectral_radius(A - B * feedback_gain(A, B, Rs, X));
  if (!(closed_loop_radius < 1.0)) {
    throw std::runtime_error(
        "solve_dare: no stabilising solution found (spectral radius of A - B K = " +
        std::to_string(closed_loop_radius) +
        "); (A, B) may not be stabilisable or (A, Q) not detectable");
  }
  return {X, dare_relative_residual(A, B, Q, R, X), iterations};
}

double dare_relative_residual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                              const MatrixXd& R, const MatrixXd& X) {
  return relative_norm(riccati_residual(A, B, Q, R, X), X);
}

}  // namespace bikeofc::core
