// Tests of the zero-order-hold discretisation: against independent quadrature, closed forms,
// and input errors.

#include "discretisation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>
#include <utility>
#include <vector>

#include "bikeofc/core/check.hpp"

namespace bikeofc::core {
namespace {

using Eigen::MatrixXd;

double relative_error(const MatrixXd& actual, const MatrixXd& expected) {
  return (actual - expected).norm() / expected.norm();  // Frobenius
}

// Gauss-Legendre nodes and weights on [-1, 1] by Newton's method on P_n (Golub-Welsch is not
// needed for the modest orders used here).
std::vector<std::pair<double, double>> gauss_legendre(int order) {
  std::vector<std::pair<double, double>> rule;
  for (int i = 1; i <= order; ++i) {
    double x = std::cos(std::numbers::pi * (i - 0.25) / (order + 0.5));
    double derivative = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;  // three-term recurrence for P_order(x)
      for (int k = 2; k <= order; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = order * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.emplace_back(x, 2.0 / ((1.0 - x * x) * derivative * derivative));
  }
  return rule;
}

struct QuadratureIntegrals {
  MatrixXd input;  // integral_0^h expm(A s) ds B
  MatrixXd noise;  // integral_0^h expm(A s) G expm(A^T s) ds
};

// Composite Gauss-Legendre, 16 points on each of `panels` equal panels. Each node's
// exponential is computed afresh from A s, independently of the augmented matrices under test.
QuadratureIntegrals quadrature(const MatrixXd& A, const MatrixXd& B, const MatrixXd& G, double h,
                               int panels) {
  const auto rule = gauss_legendre(16);
  const double width = h / panels;
  QuadratureIntegrals result{MatrixXd::Zero(A.rows(), B.cols()),
                             MatrixXd::Zero(A.rows(), A.cols())};
  for (int panel = 0; panel < panels; ++panel) {
    const double centre = (panel + 0.5) * width;
    for (const auto& [node, weight] : rule) {
      const MatrixXd E = (A * (centre + 0.5 * width * node)).exp();
      const double w = 0.5 * width * weight;
      result.input += w * E * B;
      result.noise += w * E * G * E.transpose();
    }
  }
  return result;
}

// Uniform in [-1, 1) from the raw mt19937 output, which the standard fixes bit for bit
// (std::uniform_real_distribution is implementation-defined).
MatrixXd fixed_random_matrix(std::mt19937& generator, Eigen::Index rows, Eigen::Index cols) {
  MatrixXd M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) {
      M(i, j) = 2.0 * (static_cast<double>(generator()) / 4294967296.0) - 1.0;
    }
  }
  return M;
}

// A 6-state system with eigenvalues -10, -2.5, 0.7, 4 and -0.5 +- 8i (stable and unstable
// modes, spectral radius 10) in a fixed random basis; B 6x2; G = B Phi B^T.
struct TestSystem {
  MatrixXd A, B, G;
};

TestSystem mixed_stability_system() {
  std::mt19937 generator(20230214u);
  MatrixXd D = MatrixXd::Zero(6, 6);
  D.diagonal().head(4) << -10.0, -2.5, 0.7, 4.0;
  D.bottomRightCorner(2, 2) << -0.5, 8.0, -8.0, -0.5;
  const MatrixXd V = MatrixXd::Identity(6, 6) + 0.5 * fixed_random_matrix(generator, 6, 6);
  // A = V D V^-1, i.e. A^T = V^-T (V D)^T.
  const MatrixXd A = V.transpose().partialPivLu().solve((V * D).transpose()).transpose();
  const MatrixXd B = fixed_random_matrix(generator, 6, 2);
  const MatrixXd Phi = Eigen::Vector2d(0.7, 1.3).asDiagonal();
  return {A, B, B * Phi * B.transpose()};
}

TEST(DiscretisationTestSystem, HasStableAndUnstableModesUpToTen) {
  const TestSystem s = mixed_stability_system();
  const Eigen::VectorXcd eigenvalues = s.A.eigenvalues();
  EXPECT_NEAR(eigenvalues.cwiseAbs().maxCoeff(), 10.0, 1e-10);
  EXPECT_LT(eigenvalues.real().minCoeff(), 0.0);
  EXPECT_GT(eigenvalues.real().maxCoeff(), 0.0);
}

class DiscretiseAgainstQuadrature : public testing::TestWithParam<double> {};

TEST_P(DiscretiseAgainstQuadrature, InputAndNoiseIntegralsAgreeToTenDigits) {
  const double h = GetParam();
  const TestSystem s = mixed_stability_system();
  const DiscretisedSystem d = discretise(s.A, s.B, s.G, h);
  // 64 panels of 16 points: |lambda| * panel width <= 20 * 0.5 / 64 for the noise integrand,
  // far inside the range where 16-point Gauss-Legendre is exact to rounding.
  const QuadratureIntegrals q = quadrature(s.A, s.B, s.G, h, 64);
  EXPECT_LE(relative_error(d.Bh, q.input), 1e-10);
  EXPECT_LE(relative_error(d.Wh, q.noise), 1e-10);
  EXPECT_LE(relative_error(d.Ah, (s.A * h).exp()), 1e-12);
  EXPECT_EQ((d.Wh - d.Wh.transpose()).norm(), 0.0);
}

TEST_P(DiscretiseAgainstQuadrature, QuadratureItselfHasConverged) {
  // Halving the panels changes the quadrature far below the 1e-10 tolerance used above, so a
  // failure there is the discretisation's, not the reference's.
  const double h = GetParam();
  const TestSystem s = mixed_stability_system();
  const QuadratureIntegrals fine = quadrature(s.A, s.B, s.G, h, 64);
  const QuadratureIntegrals coarse = quadrature(s.A, s.B, s.G, h, 32);
  EXPECT_LE(relative_error(coarse.input, fine.input), 1e-13);
  EXPECT_LE(relative_error(coarse.noise, fine.noise), 1e-13);
}

INSTANTIATE_TEST_SUITE_P(ControlIntervals, DiscretiseAgainstQuadrature, testing::Values(0.02, 0.5));

TEST(Discretise, ZeroDynamicsGiveLinearIntegrals) {
  // A = 0: expm(A s) = I, so Bh = h B and Wh = h G.
  const double h = 0.37;
  const MatrixXd A = MatrixXd::Zero(3, 3);
  const MatrixXd B = (MatrixXd(3, 2) << 1.0, -2.0, 0.5, 3.0, -1.5, 0.25).finished();
  const MatrixXd G = B * B.transpose() + MatrixXd::Identity(3, 3);
  const DiscretisedSystem d = discretise(A, B, G, h);
  EXPECT_LE((d.Ah - MatrixXd::Identity(3, 3)).norm(), 1e-15);  // absolute
  EXPECT_LE(relative_error(d.Bh, h * B), 1e-15);
  EXPECT_LE(relative_error(d.Wh, h * G), 1e-15);
}

TEST(Discretise, ScalarSystemMatchesClosedForms) {
  // Bh = (e^{a h} - 1) / a b, Wh = g (e^{2 a h} - 1) / (2 a), for a of either sign.
  for (const double a : {-3.0, 1.3}) {
    const double b = 0.8, g = 2.5, h = 0.2;
    const DiscretisedSystem d = discretise(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, b),
                                           MatrixXd::Constant(1, 1, g), h);
    EXPECT_NEAR(d.Ah(0, 0), std::exp(a * h), 1e-15 * std::exp(a * h)) << "a = " << a;
    const double Bh = std::expm1(a * h) / a * b;
    const double Wh = g * std::expm1(2.0 * a * h) / (2.0 * a);
    EXPECT_NEAR(d.Bh(0, 0), Bh, 1e-14 * std::abs(Bh)) << "a = " << a;  // relative
    EXPECT_NEAR(d.Wh(0, 0), Wh, 1e-14 * std::abs(Wh)) << "a = " << a;
  }
}

TEST(Discretise, DiagonalDynamicsExponentiateElementwise) {
  const Eigen::Vector4d lambda(-20.0, -0.3, 0.0, 5.0);
  const double h = 0.1;
  const DiscretisedSystem d =
      discretise(MatrixXd(lambda.asDiagonal()), MatrixXd::Ones(4, 1), MatrixXd::Identity(4, 4), h);
  const MatrixXd expected = (lambda * h).array().exp().matrix().asDiagonal();
  EXPECT_LE(relative_error(d.Ah, expected), 1e-15);
  EXPECT_LE((d.Ah - MatrixXd(d.Ah.diagonal().asDiagonal())).norm(), 0.0);  // stays diagonal
}

TEST(Discretise, DoubleIntegratorNeedsNoInverseOfA) {
  // A = [[0, 1], [0, 0]] is singular; exact: Ah = [[1, h], [0, 1]], Bh = [h^2/2, h],
  // Wh = g [[h^3/3, h^2/2], [h^2/2, h]] for G = g b b^T with b = [0, 1].
  const double h = 0.02, g = 3.0;
  const MatrixXd A = (MatrixXd(2, 2) << 0.0, 1.0, 0.0, 0.0).finished();
  const MatrixXd B = (MatrixXd(2, 1) << 0.0, 1.0).finished();
  const DiscretisedSystem d = discretise(A, B, g * B * B.transpose(), h);
  const MatrixXd Ah = (MatrixXd(2, 2) << 1.0, h, 0.0, 1.0).finished();
  const MatrixXd Bh = (MatrixXd(2, 1) << h * h / 2.0, h).finished();
  const MatrixXd Wh =
      g * (MatrixXd(2, 2) << h * h * h / 3.0, h * h / 2.0, h * h / 2.0, h).finished();
  ASSERT_TRUE(d.Ah.allFinite() && d.Bh.allFinite() && d.Wh.allFinite());
  EXPECT_LE(relative_error(d.Ah, Ah), 1e-15);
  EXPECT_LE(relative_error(d.Bh, Bh), 1e-14);
  EXPECT_LE(relative_error(d.Wh, Wh), 1e-13);
}

// Mismatched dimensions are a programmer's mistake (InternalError, not a bad argument).
TEST(Discretise, RejectsMismatchedDimensionsAsInternalErrorsAndNonPositiveStepAsBadArgument) {
  const MatrixXd A = MatrixXd::Identity(2, 2);
  const MatrixXd B = MatrixXd::Ones(2, 1);
  const MatrixXd G = MatrixXd::Identity(2, 2);
  EXPECT_THROW(discretise(MatrixXd::Ones(2, 3), B, G, 0.02), InternalError);
  EXPECT_THROW(discretise(A, MatrixXd::Ones(3, 1), G, 0.02), InternalError);
  EXPECT_THROW(discretise(A, B, MatrixXd::Identity(3, 3), 0.02), InternalError);
  EXPECT_THROW(discretise(A, B, G, 0.0), std::invalid_argument);
  EXPECT_THROW(discretise(A, B, G, -0.02), std::invalid_argument);
  EXPECT_THROW(discretise(A, B, G, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace bikeofc::core
