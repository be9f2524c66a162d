// Each convention of MODEL.md section 6 changes what it should, and nothing else.

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "bikeofc/core/lqg_design.hpp"
#include "bikeofc/core/trial.hpp"
#include "lanes/random_stream.hpp"
#include "linearisation.hpp"
#include "sdp_model.hpp"
#include "test_support.hpp"

namespace bikeofc::core {
namespace {

using test::Compare;
using test::matrices_near;

// Damping ratio of the steering equation I delta'' + C delta' + K delta = T, read off A.
double steering_damping_ratio(const LinearStateSpace& ss) {
  const double stiffness_over_inertia = -ss.A(3, 0);
  const double damping_over_inertia = -ss.A(3, 3);
  return damping_over_inertia / (2.0 * std::sqrt(stiffness_over_inertia));
}

TEST(Conventions, CriticalDampingGivesDampingRatioOneInTheSteeringEquation) {
  ModelSpec literal, critical;
  critical.joints.damping = DampingConvention::critical;
  const LinearStateSpace a = linearise(literal, 4.3), b = linearise(critical, 4.3);
  EXPECT_NEAR(steering_damping_ratio(b), 1.0, 1e-12);
  // Literal: C = 2 zeta tau = 0.66, far below critical (5.25).
  EXPECT_NEAR(steering_damping_ratio(a), 0.66 / (2.0 * std::sqrt(0.8665 * 0.8665 / (0.33 * 0.33))),
              1e-12);
  // Nothing else: only the damping columns (the rates) of A change; B and stiffness do not.
  EXPECT_TRUE(matrices_near(a.A.leftCols<3>(), b.A.leftCols<3>(), 0.0, Compare::absolute));
  EXPECT_TRUE(matrices_near(a.B, b.B, 0.0, Compare::absolute));
  EXPECT_FALSE(matrices_near(a.A.rightCols<3>(), b.A.rightCols<3>(), 1e-3, Compare::absolute));
}

TEST(Conventions, CriticalDampingOfTheHipIsCriticalForTheUpperBody) {
  ModelSpec critical;
  critical.joints.damping = DampingConvention::critical;
  const SdpConstants c = sdp_constants(critical, 4.3);
  EXPECT_NEAR(c.hip_damping / (2.0 * std::sqrt(c.hip_stiffness * c.d5)), 1.0, 1e-12);
  EXPECT_NEAR(c.steer_damping, 2.0 * 0.8665 / 0.33, 1e-12);  // 5.25, MODEL.md section 6 item 1
}

TEST(Conventions, InternalHipTorqueCannotMoveTheCombinedCogAtFirstOrder) {
  ModelSpec internal, upper;
  upper.hip_torque = HipTorqueForm::upper_body;
  const LinearStateSpace a = linearise(internal, 4.3), b = linearise(upper, 4.3);
  // Angular momentum about the base: d1 phi1'' + d2 phi2'' (weighted by the mass matrix)
  // gets no contribution from an internal torque, but does from one on the upper body.
  const SdpConstants c = sdp_constants(internal, 4.3);
  auto base_moment = [&](const LinearStateSpace& ss) {
    return (c.d3 + c.d4) * ss.B(4, 1) + (c.d4 + c.d5) * ss.B(5, 1);
  };
  EXPECT_NEAR(base_moment(a), 0.0, 1e-12);
  EXPECT_GT(std::abs(base_moment(b)), 0.5);
  // Nothing else: A and the steering input column are identical.
  EXPECT_TRUE(matrices_near(a.A, b.A, 0.0, Compare::absolute));
  EXPECT_TRUE(matrices_near(a.B.col(0), b.B.col(0), 0.0, Compare::absolute));
}

TEST(Conventions, CurrentKalmanFormIsThePredictorGainWithoutTheTransition) {
  PointSpec predictor, current;
  current.controller.ofc().kalman_form = KalmanForm::current;
  const LqgDesign a = design_lqg(predictor), b = design_lqg(current);
  EXPECT_TRUE(matrices_near(a.kalman_gain, a.Ah * b.kalman_gain, 1e-12, Compare::relative));
  EXPECT_TRUE(matrices_near(a.lqr_gain, b.lqr_gain, 0.0, Compare::absolute));
  EXPECT_TRUE(matrices_near(a.S, b.S, 0.0, Compare::absolute));
}

TEST(Conventions, WhiteNoiseModelScalesLearnedSensorNoiseByOneOverH) {
  PointSpec paper, white;
  white.controller.noise_model = NoiseModel::white;
  const LqgDesign a = design_lqg(paper), b = design_lqg(white);
  const double h = paper.trial.control_interval();
  EXPECT_TRUE(matrices_near(b.Psi_h, a.Psi_h / (h * h), 1e-12, Compare::relative));
  EXPECT_TRUE(matrices_near(a.Sigma_h, b.Sigma_h, 0.0, Compare::absolute));
  EXPECT_TRUE(matrices_near(a.lqr_gain, b.lqr_gain, 0.0, Compare::absolute));
}

TEST(Conventions, WhiteNoiseModelChangesTheSimulatedNoise) {
  PointSpec paper, white;
  paper.trial.duration = 1;
  white.trial.duration = 1;
  white.controller.noise_model = NoiseModel::white;
  const PreparedPoint a = prepare_point(paper), b = prepare_point(white);
  std::vector<TraceSample> ta, tb;
  run_trial_traced(a, {1, 0, 0}, ta);
  run_trial_traced(b, {1, 0, 0}, tb);
  // Same key, same normal variates: the held motor noise z - u of the first interval is
  // sqrt(h c) n in one and sqrt(c / h) n in the other, a ratio of 1 / h.
  const Eigen::Vector2d noise_paper = ta[1].input + a.design().lqr_gain * ta[1].estimate;
  const Eigen::Vector2d noise_white = tb[1].input + b.design().lqr_gain * tb[1].estimate;
  const double h = paper.trial.control_interval();
  EXPECT_NEAR(noise_white(0) / noise_paper(0), 1.0 / h, 1e-9 / h);
  EXPECT_NEAR(noise_white(1) / noise_paper(1), 1.0 / h, 1e-9 / h);
  // And the paper's scale itself: the stream's 7th and 8th variates (after the six of the
  // sensor) times sqrt(h c).
  LaneNormalStreams<double> stream;
  stream.start_lane(0, {1, 0, 0});
  const std::array<double, 8> normals = stream.next_normals<4>({true});
  EXPECT_NEAR(noise_paper(0), std::sqrt(h * 0.015) * normals[6], 1e-12);
  EXPECT_NEAR(noise_paper(1), std::sqrt(h * 0.015) * normals[7], 1e-12);
}

TEST(Conventions, ExactSlipAngleLeavesTheLinearModelUnchanged) {
  ModelSpec linear, exact;
  exact.slip_angle = SlipAngleForm::exact;
  const LinearStateSpace a = linearise(linear, 4.3), b = linearise(exact, 4.3);
  EXPECT_TRUE(matrices_near(a.A, b.A, 1e-15, Compare::absolute));
  EXPECT_TRUE(matrices_near(a.B, b.B, 0.0, Compare::absolute));
}

TEST(Conventions, DefaultsAreThoseOfModelSpec) {
  const PointSpec spec;
  EXPECT_EQ(spec.model.joints.damping, DampingConvention::literal);
  EXPECT_EQ(spec.model.hip_torque, HipTorqueForm::internal);
  EXPECT_EQ(spec.controller.ofc().kalman_form, KalmanForm::predictor);
  EXPECT_EQ(spec.controller.noise_model, NoiseModel::paper);
  EXPECT_EQ(spec.model.slip_angle, SlipAngleForm::linear);
  EXPECT_DOUBLE_EQ(spec.controller.noise.steer, 0.015);
  EXPECT_DOUBLE_EQ(spec.trial.control_interval(), 0.02);
}

}  // namespace
}  // namespace bikeofc::core
