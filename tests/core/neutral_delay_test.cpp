// Delay equations of neutral type (characteristic_roots.hpp): the rightmost roots against
// roots found independently, the difference operator's check, the retarded case unchanged,
// and long method-of-steps simulations on both sides of a stability boundary.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

#include "bikeofc/core/characteristic_roots.hpp"

namespace bikeofc::core {
namespace {

using Complex = std::complex<double>;

// x'(t) + a x'(t - tau) = -b x(t) - c x(t - tau).
struct Scalar {
  double a, b, c, tau;
};

DelayEquation equation_of(const Scalar& e) {
  DelayEquation equation;
  equation.A0 = Eigen::MatrixXd::Constant(1, 1, -e.b);
  if (e.c != 0.0) equation.terms.push_back({Eigen::MatrixXd::Constant(1, 1, -e.c), e.tau});
  equation.neutral.push_back({Eigen::MatrixXd::Constant(1, 1, e.a), e.tau});
  return equation;
}

// f(s) = s (1 + a e^{-s tau}) + b + c e^{-s tau}, written out here, not taken from the solver.
Complex quasi_polynomial(const Scalar& e, Complex s) {
  const Complex decay = std::exp(-s * e.tau);
  return s * (1.0 + e.a * decay) + e.b + e.c * decay;
}

// The rightmost root with |Im s| <= max_frequency, by Newton on f from a grid of starts.
Complex reference_rightmost_root(const Scalar& e, double max_frequency) {
  Complex best(-std::numeric_limits<double>::infinity(), 0.0);
  for (double re = -4.0; re <= 2.0; re += 0.25) {
    for (double im = 0.0; im <= max_frequency; im += 0.25) {
      Complex s(re, im);
      bool converged = false;
      for (int iteration = 0; iteration < 100 && !converged; ++iteration) {
        const Complex decay = std::exp(-s * e.tau);
        const Complex f = s * (1.0 + e.a * decay) + e.b + e.c * decay;
        const Complex df = 1.0 + e.a * decay - e.tau * decay * (e.a * s + e.c);
        const Complex step = f / df;
        s -= step;
        if (!std::isfinite(s.real()) || !std::isfinite(s.imag())) break;
        converged = std::abs(step) < 1e-14 * (1.0 + std::abs(s));
      }
      if (converged && std::abs(s.imag()) <= max_frequency &&
          std::abs(quasi_polynomial(e, s)) < 1e-10 * (1.0 + std::abs(s)) && s.real() > best.real())
        best = s;
    }
  }
  return best;
}

TEST(NeutralDelayEquation, RightmostRootsAgreeWithNewtonOnTheScalarQuasiPolynomial) {
  for (const Scalar& e :
       {Scalar{0.5, 1.0, 0.0, 1.0}, Scalar{-0.6, 0.2, 0.0, 0.7}, Scalar{0.3, 0.0, 1.5, 1.0},
        Scalar{-0.4, 0.5, 2.0, 0.5}, Scalar{0.8, 0.1, 0.3, 2.0}}) {
    const CharacteristicRoots roots = rightmost_roots(equation_of(e));
    const Complex reference = reference_rightmost_root(e, 12.0);
    ASSERT_TRUE(std::isfinite(reference.real()));
    EXPECT_NEAR(roots.spectral_abscissa, reference.real(), 1e-6)
        << "a " << e.a << " b " << e.b << " c " << e.c << " tau " << e.tau;
    EXPECT_NEAR(std::abs(roots.roots.front().imag()), std::abs(reference.imag()), 1e-6);
    EXPECT_LT(roots.residual, 1e-12);
    for (const Complex& s : roots.roots)
      EXPECT_LT(std::abs(quasi_polynomial(e, s)), 1e-10 * (1.0 + std::abs(s))) << s;
    // One neutral delay: the companion check, c_D = ln|a| / tau exactly.
    EXPECT_EQ(roots.difference.check, DifferenceOperatorCheck::companion);
    EXPECT_NEAR(roots.difference.radius, std::abs(e.a), 1e-14);
    EXPECT_NEAR(roots.difference.abscissa, std::log(std::abs(e.a)) / e.tau, 1e-12);
    EXPECT_EQ(roots.stable, reference.real() < 0.0);
  }
}

TEST(NeutralDelayEquation, CrossesTheImaginaryAxisWhereTheClosedFormSays) {
  // x'(t) + a x'(t - 1) = -c x(t - 1): at s = i w, w (cos w + a) = 0 and c = w sin w, so the
  // boundary is c* = w sin w with w = arccos(-a).
  const double a = 0.3;
  const double w = std::acos(-a);
  const double critical = w * std::sin(w);
  const CharacteristicRoots at = rightmost_roots(equation_of({a, 0.0, critical, 1.0}));
  EXPECT_NEAR(at.spectral_abscissa, 0.0, 1e-10);
  EXPECT_NEAR(std::abs(at.roots.front().imag()), w, 1e-10);
  EXPECT_TRUE(rightmost_roots(equation_of({a, 0.0, critical - 1e-3, 1.0})).stable);
  EXPECT_FALSE(rightmost_roots(equation_of({a, 0.0, critical + 1e-3, 1.0})).stable);
}

TEST(NeutralDelayEquation, AnUnstableDifferenceOperatorIsUnstableWhateverTheRest) {
  // |a| > 1: the chain of roots near Re s = ln|a| / tau > 0, for any b.
  for (const double b : {0.5, 5.0, 50.0}) {
    const CharacteristicRoots roots = rightmost_roots(equation_of({1.5, b, 0.0, 1.0}));
    EXPECT_FALSE(roots.stable) << b;
    EXPECT_FALSE(roots.difference.stable);
    EXPECT_NEAR(roots.difference.abscissa, std::log(1.5), 1e-12);
    EXPECT_GT(roots.spectral_abscissa, 0.0) << b;
  }
  // |a| = 1: every root is in the left half-plane (|i w + b| = |a w| has no solution) but
  // they accumulate at the imaginary axis: not strongly stable, so never called stable.
  for (const double a : {1.0, -1.0}) {
    const CharacteristicRoots roots = rightmost_roots(equation_of({a, 1.0, 0.0, 1.0}));
    EXPECT_LT(roots.spectral_abscissa, 0.0) << a;
    EXPECT_FALSE(roots.difference.stable) << a;
    EXPECT_FALSE(roots.stable) << a;
  }
}

TEST(NeutralDelayEquation, CommensurateDelaysUseTheCompanionAndOthersTheNormBound) {
  // x'(t) + 0.5 x'(t - 0.2) + 0.3 x'(t - 0.3) = -x(t): base 0.1, 1 + 0.5 mu^-2 + 0.3 mu^-3 = 0.
  DelayEquation equation;
  equation.A0 = Eigen::MatrixXd::Constant(1, 1, -1.0);
  equation.neutral.push_back({Eigen::MatrixXd::Constant(1, 1, 0.5), 0.2});
  equation.neutral.push_back({Eigen::MatrixXd::Constant(1, 1, 0.3), 0.3});
  const DifferenceOperatorStability commensurate = difference_operator_stability(equation);
  EXPECT_EQ(commensurate.check, DifferenceOperatorCheck::companion);
  EXPECT_NEAR(commensurate.base_delay, 0.1, 1e-15);
  // The largest |mu| solving mu^3 + 0.5 mu + 0.3 = 0, by its companion written out here.
  Eigen::Matrix3d cubic;
  cubic << 0.0, -0.5, -0.3, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0;
  const double radius = cubic.eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_NEAR(commensurate.radius, radius, 1e-12);
  EXPECT_NEAR(commensurate.abscissa, std::log(radius) / 0.1, 1e-10);
  EXPECT_TRUE(commensurate.stable);

  equation.neutral[1].delay = 0.2 * std::numbers::sqrt2;  // incommensurate with 0.2
  const DifferenceOperatorStability bound = difference_operator_stability(equation);
  EXPECT_EQ(bound.check, DifferenceOperatorCheck::norm_bound);
  EXPECT_NEAR(bound.radius, 0.8, 1e-14);
  EXPECT_TRUE(bound.stable);
  EXPECT_TRUE(std::isnan(bound.abscissa));
  equation.neutral[1].matrix(0, 0) = -0.6;  // 0.5 + 0.6 > 1: not proven stable
  EXPECT_FALSE(difference_operator_stability(equation).stable);
  EXPECT_FALSE(rightmost_roots(equation).stable);
}

TEST(NeutralDelayEquation, WithoutNeutralTermsTheResultIsTodaysBitForBit) {
  // A zero neutral matrix changes no bit of the retarded result, and is no difference
  // operator.
  DelayEquation retarded;
  retarded.A0 = (Eigen::MatrixXd(2, 2) << 0.0, 1.0, -1.0, -0.2).finished();
  retarded.terms.push_back({(Eigen::MatrixXd(2, 2) << 0.0, 0.0, -0.5, 0.0).finished(), 0.3});
  retarded.terms.push_back({(Eigen::MatrixXd(2, 2) << 0.1, 0.0, 0.0, -0.3).finished(), 1.0});
  DelayEquation zero = retarded;
  zero.neutral.push_back({Eigen::MatrixXd::Zero(2, 2), 0.3});
  const CharacteristicRoots today = rightmost_roots(retarded);
  const CharacteristicRoots with_zero = rightmost_roots(zero);
  ASSERT_EQ(today.roots.size(), with_zero.roots.size());
  for (std::size_t i = 0; i < today.roots.size(); ++i)
    EXPECT_EQ(today.roots[i], with_zero.roots[i]);
  EXPECT_EQ(today.residual, with_zero.residual);
  EXPECT_EQ(today.difference.check, DifferenceOperatorCheck::none);
  EXPECT_EQ(with_zero.difference.check, DifferenceOperatorCheck::none);
  EXPECT_TRUE(today.difference.stable);
  EXPECT_EQ(today.stable, today.spectral_abscissa < 0.0);
}

// x'(t) + a x'(t - 1) = -c x(t - 1) from x = 1 on [-1, 0] (x' = 0 there), by the method of
// steps on a grid of 1/m: the derivative at the midpoints depends only on the past, so the
// midpoint rule is explicit and never straddles the derivative's jumps at whole t. Returns
// the growth rate of max |x| between the windows [T - 60, T - 40] and [T - 20, T].
double simulated_growth_rate(double a, double c, double duration) {
  const int m = 400;
  const int steps = static_cast<int>(duration) * m;
  std::vector<double> x(steps + m + 1, 1.0);  // x[k + m] = x(k / m), k >= -m
  std::vector<double> slope(steps + m, 0.0);  // slope[k + m] = x'((k + 1/2) / m)
  for (int k = 0; k < steps; ++k) {
    const double delayed_x = 0.5 * (x[k] + x[k + 1]);  // x((k + 1/2) / m - 1)
    slope[k + m] = -a * slope[k] - c * delayed_x;
    x[k + m + 1] = x[k + m] + slope[k + m] / m;
  }
  const auto window_max = [&](double from, double to) {
    double out = 0.0;
    for (int k = static_cast<int>(from * m); k <= static_cast<int>(to * m); ++k)
      out = std::max(out, std::abs(x[k + m]));
    return out;
  };
  return std::log(window_max(duration - 20, duration) / window_max(duration - 60, duration - 40)) /
         40.0;
}

TEST(NeutralDelayEquation, LongSimulationsDecayAndGrowOnTheSidesTheRootsSay) {
  const double a = 0.3;
  const double w = std::acos(-a);
  const double critical = w * std::sin(w);
  for (const double factor : {0.9, 1.1}) {
    const double c = factor * critical;
    const CharacteristicRoots roots = rightmost_roots(equation_of({a, 0.0, c, 1.0}));
    const double rate = simulated_growth_rate(a, c, 300.0);
    EXPECT_EQ(roots.stable, factor < 1.0);
    EXPECT_EQ(rate < 0.0, factor < 1.0) << rate;
    // The envelope grows or decays at the rightmost root's rate.
    EXPECT_NEAR(rate, roots.spectral_abscissa, 5e-3) << factor;
  }
  // a > 1 with a stabilising retarded part: the chain of roots near ln(a) still grows.
  const CharacteristicRoots neutral_unstable = rightmost_roots(equation_of({1.2, 0.0, 0.2, 1.0}));
  EXPECT_FALSE(neutral_unstable.stable);
  EXPECT_GT(simulated_growth_rate(1.2, 0.2, 100.0), 0.5 * std::log(1.2));
}

}  // namespace
}  // namespace bikeofc::core
