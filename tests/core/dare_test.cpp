// Tests of the DARE solver: the DAREX benchmark collection, a closed form, and input errors.

#include "dare.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "bikeofc/core/check.hpp"
#include "test_support.hpp"

namespace bikeofc::core {
namespace {

using test::matrix_from_json;

using Eigen::MatrixXd;

struct DarexCase {
  std::string label;
  MatrixXd A, B, Q, R;
  bool R_flagged_positive_definite = false;  // the file's "R_positive_definite"
};

// GoogleTest shows a failing case by its label instead of its bytes.
void PrintTo(const DarexCase& c, std::ostream* out) { *out << c.label; }

// The file's flag is not trusted: darex #4 is flagged positive definite, but its
// R = [[9, 3], [3, 1]] has determinant 0 (eigenvalues 0 and 10), so R is singular. The test
// decides from the pivots of a pivoted LDL^T of R (same signs as the eigenvalues, by
// Sylvester's law of inertia), relative to the largest.
bool is_positive_definite(const MatrixXd& R) {
  const Eigen::VectorXd pivots = R.ldlt().vectorD();
  return pivots.minCoeff() > 1e-12 * pivots.cwiseAbs().maxCoeff();
}

std::string darex_path() { return std::string(BIKEOFC_TEST_DATA_DIR) + "/darex.json"; }

// Read once; an unreadable file gives no cases, which GoogleTest reports as an
// uninstantiated suite, and DarexReference.FileHoldsSixteenCases fails with the reason.
const std::vector<DarexCase>& darex_cases() {
  static const std::vector<DarexCase> cases = [] {
    std::vector<DarexCase> result;
    std::ifstream file(darex_path());
    if (!file) return result;
    const nlohmann::json document = nlohmann::json::parse(file, nullptr, false);
    if (document.is_discarded() || !document.contains("cases")) return result;
    for (const auto& entry : document.at("cases")) {
      result.push_back({entry.at("label").get<std::string>(), matrix_from_json(entry.at("A")),
                        matrix_from_json(entry.at("B")), matrix_from_json(entry.at("Q")),
                        matrix_from_json(entry.at("R")),
                        entry.at("R_positive_definite").get<bool>()});
    }
    return result;
  }();
  return cases;
}

// The published accuracy target (MODEL.md section 3): 1e-10, 1e-8 for the two
// ill-conditioned cases.
double residual_bound(const std::string& label) {
  return (label == "darex #12" || label == "darex #13") ? 1e-8 : 1e-10;
}

std::string test_name(const testing::TestParamInfo<DarexCase>& info) {
  std::string name;
  for (const char c : info.param.label) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      name += c;
    } else if (!name.empty() && name.back() != '_') {
      name += '_';
    }
  }
  return name;
}

std::string scientific(double value) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << value;
  return out.str();
}

class Darex : public testing::TestWithParam<DarexCase> {};

TEST(DarexReference, FileHoldsSixteenCases) {
  EXPECT_EQ(darex_cases().size(), 16u) << "could not read the cases of " << darex_path();
}

TEST(DarexReference, OnlyDarex4DisagreesWithItsPositiveDefiniteFlag) {
  // Guards the reason for not trusting the flag: if the file is corrected or changes, this
  // says so instead of the suite silently testing something else.
  for (const DarexCase& c : darex_cases()) {
    const bool expected =
        c.label == "darex #4" ? !c.R_flagged_positive_definite : c.R_flagged_positive_definite;
    EXPECT_EQ(is_positive_definite(c.R), expected) << c.label;
  }
}

TEST_P(Darex, SolvesEveryCaseWithPositiveDefiniteRToPublishedAccuracyOrRefusesSingularR) {
  const DarexCase& c = GetParam();
  if (!is_positive_definite(c.R)) {
    EXPECT_THROW(solve_dare(c.A, c.B, c.Q, c.R), std::invalid_argument);
    return;
  }
  const DareSolution solution = solve_dare(c.A, c.B, c.Q, c.R);
  const MatrixXd& X = solution.X;
  RecordProperty("relative_residual", scientific(solution.relative_residual));
  RecordProperty("iterations", solution.iterations);

  // The reported residual is recomputed independently, relative to max(1, ||X||_F).
  const double residual = dare_relative_residual(c.A, c.B, c.Q, c.R, X);
  EXPECT_EQ(residual, solution.relative_residual);
  EXPECT_LE(residual, residual_bound(c.label));

  // Symmetric exactly: the solver symmetrises its result (absolute, Frobenius).
  EXPECT_EQ((X - X.transpose()).norm(), 0.0);

  // Stabilising: the closed loop A - B K has all eigenvalues strictly inside the unit circle.
  const MatrixXd K =
      (c.R + c.B.transpose() * X * c.B).partialPivLu().solve(c.B.transpose() * X * c.A);
  const double radius = (c.A - c.B * K).eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_LT(radius, 1.0);
}

INSTANTIATE_TEST_SUITE_P(DarexCollection, Darex, testing::ValuesIn(darex_cases()), test_name);

TEST(Dare, ScalarCaseMatchesClosedForm) {
  // x = a^2 x - a^2 b^2 x^2 / (r + b^2 x) + q  <=>  b^2 x^2 + (r - a^2 r - q b^2) x - q r = 0;
  // for a = 2, b = q = r = 1: x^2 - 4 x - 1 = 0, stabilising root x = 2 + sqrt(5).
  const MatrixXd A = MatrixXd::Constant(1, 1, 2.0);
  const MatrixXd B = MatrixXd::Constant(1, 1, 1.0);
  const MatrixXd Q = MatrixXd::Constant(1, 1, 1.0);
  const MatrixXd R = MatrixXd::Constant(1, 1, 1.0);
  const DareSolution solution = solve_dare(A, B, Q, R);
  EXPECT_NEAR(solution.X(0, 0), 2.0 + std::sqrt(5.0), 1e-13);  // absolute
  // The closed-loop pole a - b k with k = a x / (r + x) lies inside the unit circle.
  const double k = 2.0 * solution.X(0, 0) / (1.0 + solution.X(0, 0));
  EXPECT_LT(std::abs(2.0 - k), 1.0);
}

// A 4-state sampled system like the bicycle's: a fast stable mode (-300 1/s), an unstable
// one (+9 1/s), a lightly damped oscillation, sampled at h = 0.02 s, with rank-deficient
// state weights and, for the dual (Kalman) equation, a small measurement noise.
struct SampledSystem {
  MatrixXd Ah, Bh;
};

SampledSystem stiff_unstable_sampled_system() {
  const double h = 0.02;
  MatrixXd A(4, 4);
  A << -300.0, 1.0, 0.0, 0.0,  //
      0.0, 9.0, 2.0, 0.0,      //
      0.0, 0.0, -0.2, 15.0,    //
      5.0, 0.0, -15.0, -0.2;
  MatrixXd B(4, 2);
  B << 300.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0;
  // Ah = expm(A h) and Bh = (integral_0^h expm(A s) ds) B, from one augmented exponential.
  MatrixXd augmented = MatrixXd::Zero(6, 6);
  augmented.topLeftCorner(4, 4) = A * h;
  augmented.topRightCorner(4, 2) = B * h;
  const MatrixXd E = augmented.exp();
  return {E.topLeftCorner(4, 4), E.topRightCorner(4, 2)};
}

TEST(Dare, SolvesStiffOpenLoopUnstableSampledSystemForRegulatorAndFilter) {
  const SampledSystem s = stiff_unstable_sampled_system();
  const double h = 0.02;
  struct Problem {
    const char* name;
    MatrixXd A, B, Q, R;
  };
  const Eigen::Vector4d weights(1e-3, 1.0, 0.0, 0.0);
  const std::vector<Problem> problems = {
      {"regulator", s.Ah, s.Bh, MatrixXd(weights.asDiagonal()), MatrixXd::Identity(2, 2)},
      {"filter", s.Ah.transpose(), MatrixXd::Identity(4, 4), h * s.Bh * s.Bh.transpose(),
       1e-6 * h * MatrixXd::Identity(4, 4)},
  };
  for (const Problem& p : problems) {
    const DareSolution solution = solve_dare(p.A, p.B, p.Q, p.R);
    EXPECT_LE(solution.relative_residual, 1e-10) << p.name;
    const MatrixXd& X = solution.X;
    const MatrixXd K =
        (p.R + p.B.transpose() * X * p.B).partialPivLu().solve(p.B.transpose() * X * p.A);
    EXPECT_LT((p.A - p.B * K).eigenvalues().cwiseAbs().maxCoeff(), 1.0) << p.name;
  }
}

TEST(Dare, OpenLoopUnstableScalarCaseMatchesGeneralClosedForm) {
  const double a = 1.7, b = 0.3, q = 2.5, r = 0.4;
  const double p = r - a * a * r - q * b * b;
  const double expected = (-p + std::sqrt(p * p + 4.0 * b * b * q * r)) / (2.0 * b * b);
  const DareSolution solution =
      solve_dare(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, b),
                 MatrixXd::Constant(1, 1, q), MatrixXd::Constant(1, 1, r));
  EXPECT_NEAR(solution.X(0, 0), expected, 1e-12 * expected);  // relative
}

// EXPECT_THROW plus a check that the message names the argument at fault.
void expect_invalid_argument_naming(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                                    const MatrixXd& R, const std::string& name) {
  try {
    solve_dare(A, B, Q, R);
    ADD_FAILURE() << "expected std::invalid_argument naming " << name;
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(" " + name + " "), std::string::npos)
        << "message does not name " << name << ": " << message;
  }
}

// Wrong dimensions are the caller's bug: an InternalError naming the matrix, never an
// invalid_argument that a handler of bad input would report as a bad spec.
void expect_internal_error_naming(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                                  const MatrixXd& R, const std::string& name) {
  try {
    solve_dare(A, B, Q, R);
    ADD_FAILURE() << "expected InternalError naming " << name;
  } catch (const std::invalid_argument& error) {
    ADD_FAILURE() << "a dimension error reads as bad input: " << error.what();
  } catch (const InternalError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(" " + name + " "), std::string::npos)
        << "message does not name " << name << ": " << message;
  }
}

TEST(Dare, RejectsBadArgumentsNamingTheArgument) {
  const MatrixXd A = (MatrixXd(2, 2) << 1.1, 0.2, 0.0, 0.9).finished();
  const MatrixXd B = (MatrixXd(2, 1) << 0.0, 1.0).finished();
  const MatrixXd Q = MatrixXd::Identity(2, 2);
  const MatrixXd R = MatrixXd::Identity(1, 1);

  expect_internal_error_naming(MatrixXd::Ones(2, 3), B, Q, R, "A");  // not square
  expect_internal_error_naming(A, MatrixXd::Ones(3, 1), Q, R, "B");  // wrong rows
  expect_internal_error_naming(A, B, MatrixXd::Identity(3, 3), R, "Q");
  expect_internal_error_naming(A, B, Q, MatrixXd::Identity(2, 2), "R");
  const MatrixXd asymmetric_Q = (MatrixXd(2, 2) << 1.0, 0.5, 0.0, 1.0).finished();
  expect_invalid_argument_naming(A, B, asymmetric_Q, R, "Q");
  expect_invalid_argument_naming(A, B, Q, MatrixXd::Constant(1, 1, -1.0), "R");  // indefinite
  expect_invalid_argument_naming(A, B, Q, MatrixXd::Zero(1, 1), "R");            // singular
  const MatrixXd B2 = MatrixXd::Identity(2, 2);
  const MatrixXd indefinite_R = (MatrixXd(2, 2) << 1.0, 2.0, 2.0, 1.0).finished();
  expect_invalid_argument_naming(A, B2, Q, indefinite_R, "R");
  const MatrixXd asymmetric_R = (MatrixXd(2, 2) << 1.0, 0.1, 0.0, 1.0).finished();
  expect_invalid_argument_naming(A, B2, Q, asymmetric_R, "R");
}

TEST(Dare, ThrowsRuntimeErrorWhenNoStabilisingSolutionExists) {
  // The unstable mode 2 is not reachable from B: (A, B) is not stabilisable.
  const MatrixXd A = (MatrixXd(2, 2) << 2.0, 0.0, 0.0, 0.5).finished();
  const MatrixXd B = (MatrixXd(2, 1) << 0.0, 1.0).finished();
  EXPECT_THROW(solve_dare(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1)),
               std::runtime_error);
}

}  // namespace
}  // namespace bikeofc::core
