// Spectral radius of a loop matrix (spectral_radius.hpp).

#include "spectral_radius.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace bikeofc::core {
namespace {

// Parlett-Reinsch balancing (as LAPACK's dgebal, without permutations): a diagonal similarity
// by powers of 2 that equalises row and column norms. Eigen's EigenSolver does not balance;
// the delay lines of a predictive loop make the matrix strongly graded (A_h^T with T up to
// 200), and without balancing the eigenvalues of its nilpotent delay-line part are computed
// far from 0.
Eigen::MatrixXd balanced(Eigen::MatrixXd a) {
  const Eigen::Index n = a.rows();
  constexpr double radix = 2.0;
  bool converged = false;
  for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double c = a.col(i).cwiseAbs().sum() - std::abs(a(i, i));
      const double r = a.row(i).cwiseAbs().sum() - std::abs(a(i, i));
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0, cc = c;
      const double s = c + r;
      double g = r / radix;
      while (cc < g) {
        f *= radix;
        cc *= radix * radix;
      }
      g = r * radix;
      while (cc >= g) {
        f /= radix;
        cc /= radix * radix;
      }
      if ((c * f + r / f) < 0.95 * s) {
        converged = false;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
  return a;
}

}  // namespace

double spectral_radius(const Eigen::MatrixXd& matrix) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(balanced(matrix), false);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("eigenvalue iteration did not converge");
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace bikeofc::core
