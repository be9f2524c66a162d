// Zero-order-hold discretisation by augmented-matrix exponentials (MODEL.md section 3).
//
// Reference: C. F. Van Loan, "Computing integrals involving the matrix exponential",
// IEEE Trans. Automatic Control 23 (1978).

#include "discretisation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "bikeofc/core/check.hpp"
#include "matrix_shape.hpp"

namespace bikeofc::core {
namespace {

using Eigen::MatrixXd;

void validate(const MatrixXd& A, const MatrixXd& B, const MatrixXd& G, double h) {
  // Dimensions are the caller's invariant; h and the values are checked as arguments below.
  BIKEOFC_CHECK(A.rows() != 0 && A.rows() == A.cols(),
                "discretise: A is " + matrix_shape(A) + ": must be square, n >= 1");
  const Eigen::Index n = A.rows();
  BIKEOFC_CHECK(B.rows() == n, "discretise: B is " + matrix_shape(B) + ": must have " +
                                   std::to_string(n) + " rows (A is " + matrix_shape(A) + ")");
  BIKEOFC_CHECK(G.rows() == n && G.cols() == n,
                "discretise: G is " + matrix_shape(G) + ": must be " + matrix_shape(A) + " like A");
  if (!(h > 0.0) || !std::isfinite(h)) {
    throw std::invalid_argument("discretise: h = " + std::to_string(h) +
                                ": must be finite and > 0");
  }
  if (!A.allFinite() || !B.allFinite() || !G.allFinite()) {
    throw std::invalid_argument("discretise: A, B and G must be finite");
  }
}

}  // namespace

DiscretisedSystem discretise(const MatrixXd& A, const MatrixXd& B, const MatrixXd& G, double h) {
  validate(A, B, G, h);
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();

  // expm([[A, B], [0, 0]] h) = [[expm(A h), (integral_0^h expm(A s) ds) B], [0, I]]: both
  // blocks from one exponential, and no A^-1, so singular A (integrators) is fine.
  MatrixXd input_block = MatrixXd::Zero(n + m, n + m);
  input_block.topLeftCorner(n, n) = A * h;
  input_block.topRightCorner(n, m) = B * h;
  const MatrixXd input_exponential = input_block.exp();

  // Van Loan: expm([[-A, G], [0, A^T]] h) = [[., F12], [0, F22]] with F22 = expm(A^T h) and
  // F22^T F12 = integral_0^h expm(A s) G expm(A^T s) ds.
  MatrixXd noise_block = MatrixXd::Zero(2 * n, 2 * n);
  noise_block.topLeftCorner(n, n) = -A * h;
  noise_block.topRightCorner(n, n) = G * h;
  noise_block.bottomRightCorner(n, n) = A.transpose() * h;
  const MatrixXd noise_exponential = noise_block.exp();
  const MatrixXd Wh = noise_exponential.bottomRightCorner(n, n).transpose() *
                      noise_exponential.topRightCorner(n, n);

  // The integral is symmetric; the product above is so only up to rounding.
  return {input_exponential.topLeftCorner(n, n), input_exponential.topRightCorner(n, m),
          0.5 * (Wh + Wh.transpose())};
}

}  // namespace bikeofc::core
