// The LQG design of [M] (MODEL.md section 3): Riccati residuals, closed-loop stability and
// the invariants that the conventions of section 6 must respect.

#include "bikeofc/core/lqg_design.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "dare.hpp"
#include "linearisation.hpp"
#include "test_support.hpp"

namespace bikeofc::core {
namespace {

using test::Compare;
using test::matrices_near;

double spectral_radius(const Eigen::MatrixXd& matrix) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(matrix, false).eigenvalues().cwiseAbs().maxCoeff();
}

PointSpec point(ModelKind kind, double speed_fraction, double noise) {
  PointSpec spec;
  spec.model.kind = kind;
  spec.controller.speed_fraction = speed_fraction;
  spec.controller.noise = NoiseAmplitudes::uniform(noise);
  return spec;
}

class LqgAcrossSpeeds : public ::testing::TestWithParam<std::tuple<ModelKind, double>> {};

TEST_P(LqgAcrossSpeeds, RiccatiResidualsAreSmallAndLoopsAreStable) {
  const auto [kind, speed_fraction] = GetParam();
  const double noise = kind == ModelKind::sdp ? 0.015 : 0.1944;
  const LqgDesign d = design_lqg(point(kind, speed_fraction, noise));
  // Residuals recomputed here, independently of the solver's own report.
  EXPECT_LT(dare_relative_residual(d.Ah, d.Bh, d.Q, d.R, d.P), 1e-9);
  EXPECT_LT(
      dare_relative_residual(d.Ah.transpose(), StateMatrix::Identity(), d.Sigma_h, d.Psi_h, d.S),
      1e-9);
  EXPECT_LT(spectral_radius(d.Ah - d.Bh * d.lqr_gain), 1.0);
  EXPECT_LT(spectral_radius(d.Ah - d.kalman_gain), 1.0);  // A_h - L C with C = I
  // The LQR gain is the minimiser of the Riccati equation's quadratic form.
  const GainMatrix gain =
      (d.R + d.Bh.transpose() * d.P * d.Bh).inverse() * d.Bh.transpose() * d.P * d.Ah;
  EXPECT_TRUE(matrices_near(d.lqr_gain, gain, 1e-10, Compare::relative));
  // The open-loop plant is unstable: the controller has work to do.
  EXPECT_GT(spectral_radius(d.Ah), 1.0);
}

INSTANTIATE_TEST_SUITE_P(SpeedFractions, LqgAcrossSpeeds,
                         ::testing::Combine(::testing::Values(ModelKind::sdp, ModelKind::bdp),
                                            ::testing::Values(0.9, 0.95, 1.0, 1.05, 1.1)),
                         [](const auto& info) {
                           return std::string(to_string(std::get<0>(info.param))) +
                                  "_speed_fraction_" +
                                  std::to_string(
                                      static_cast<int>(std::lround(100 * std::get<1>(info.param))));
                         });

TEST(LqgDesign, KalmanGainDependsOnlyOnTheRatioOfLearnedCovariances) {
  PointSpec sensor = point(ModelKind::sdp, 1.0, 0.035);
  PointSpec motor = sensor;
  sensor.controller.ofc().sensor_fraction = 4.0;
  motor.controller.ofc().motor_fraction = 0.25;
  const LqgDesign a = design_lqg(sensor), b = design_lqg(motor);
  EXPECT_TRUE(matrices_near(a.kalman_gain, b.kalman_gain, 1e-10, Compare::relative));
  EXPECT_FALSE(matrices_near(a.kalman_gain,
                             design_lqg(point(ModelKind::sdp, 1.0, 0.035)).kalman_gain, 1e-3,
                             Compare::relative));
}

TEST(LqgDesign, InternalModelRunsAtTheMisestimatedSpeed) {
  const LqgDesign slow = design_lqg(point(ModelKind::sdp, 0.9, 0.015));
  const LinearStateSpace expected = linearise(ModelSpec{}, 0.9 * 4.3);
  EXPECT_TRUE(matrices_near(slow.A, expected.A, 0.0, Compare::absolute));
}

TEST(LqgDesign, StateCostWeighsTheCombinedCogLean) {
  const LqgDesign d = design_lqg(point(ModelKind::sdp, 1.0, 0.015));
  Eigen::Matrix<double, 6, 1> lean_only;
  lean_only << 0, 0.179, -0.821, 0, 0, 0;  // zero combined CoG lean, upper body leaning
  EXPECT_NEAR(lean_only.dot(d.Q * lean_only), 0.821 * 0.821, 1e-12);  // only w_phi2 phi2^2
  EXPECT_DOUBLE_EQ(d.Q(0, 0), 0.001);
  EXPECT_DOUBLE_EQ(d.Q(3, 3), 0.001);
  EXPECT_TRUE(matrices_near(d.R, Eigen::Matrix2d::Identity(), 0.0, Compare::absolute));
}

TEST(LqgDesign, LearnedNoiseFollowsThePaperConvention) {
  const PointSpec spec = point(ModelKind::sdp, 1.0, 0.02);
  const LqgDesign d = design_lqg(spec);
  const double h = 0.02;
  EXPECT_TRUE(matrices_near(d.Psi_h, StateMatrix::Identity() * h * 0.02, 1e-17, Compare::absolute));
  // Sigma_h ~ h B Phi B^T for small h (Van Loan integral, first order).
  const StateMatrix first_order = h * d.B * (0.02 * Eigen::Matrix2d::Identity()) * d.B.transpose();
  EXPECT_TRUE(matrices_near(d.Sigma_h, first_order, 0.1, Compare::relative));
}

}  // namespace
}  // namespace bikeofc::core
