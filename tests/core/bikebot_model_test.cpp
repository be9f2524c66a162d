// [W]'s rider-bikebot (MODEL.md section 7) checked against identities: energy, equilibrium,
// symmetry, finite differences and a hand linearisation; and the plant the trial integrates.

#include "bikebot_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "lanes/lane_plants.hpp"
#include "test_support.hpp"
#include "width_one.hpp"

namespace bikeofc::core {
namespace {

using test::Compare;
using test::matrices_near;

ModelSpec bikebot_model(double speed = 2.0) {
  ModelSpec model;
  model.kind = ModelKind::bikebot;
  model.speed = speed;
  return model;
}

BikebotState generic_state() { return {0.21, -0.34, 0.9, -1.3}; }
BikebotInput generic_input() { return {0.17, -0.6, 12.0}; }

TEST(Bikebot, UnsteeredUnforcedPlantConservesEnergy) {
  // With delta = delta' = 0 there is no yaw, whatever the speed: a double inverted pendulum
  // whose energy bikebot_energy writes from the bodies' velocities, not from M(q).
  const ModelSpec model = bikebot_model(2.0);
  const BikebotConstants c = bikebot_constants(model);
  const BikebotImposedSteerPlant bikebot(model);
  const BikebotImposedSteerLanes<double> plant(bikebot);
  State x;
  x << 0.0, 0.1, 0.1 - 0.3, 0.0, 0.3, 0.3 - 1.0;  // phi_b = 0.1, phi_h = -0.3 (relative)
  const auto energy = [&c](const State& s) {
    return bikebot_energy(c, BikebotState{s(1), s(2) - s(1), s(4), s(5) - s(4)});
  };
  const double initial = energy(x);
  DormandPrinceLanes<double> integrator(1e-12, 1e-14);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {  // 0.5 s in 10 ms intervals, before it falls over
    x = test::advance(integrator, plant, x, Input::Zero(), 0.01);
    worst = std::max(worst, std::abs(energy(x) - initial) / std::abs(initial));
  }
  ASSERT_LT(std::abs(x(1)), 1.5);
  EXPECT_LT(worst, 1e-9);
  // And the check has teeth: steering at a constant rate turns the frame and does work.
  State y;
  y << 0.0, 0.1, 0.1 - 0.3, 0.2, 0.3, 0.3 - 1.0;
  for (int k = 0; k < 50; ++k) y = test::advance(integrator, plant, y, Input::Zero(), 0.01);
  const double steered = bikebot_energy(c, BikebotState{y(1), y(2) - y(1), y(4), y(5) - y(4)});
  EXPECT_GT(std::abs(steered - initial), 1e-4 * std::abs(initial));
}

TEST(Bikebot, UprightIsAnEquilibriumAtEverySpeed) {
  for (double speed : {0.5, 2.0, 8.0}) {
    const BikebotConstants c = bikebot_constants(bikebot_model(speed));
    const BikebotState rate =
        bikebot_derivative<double>(c, BikebotState::Zero(), BikebotInput::Zero());
    EXPECT_EQ(rate, BikebotState::Zero()) << "speed " << speed;
  }
}

TEST(Bikebot, MirrorStateGivesMirrorRate) {
  for (HipTorqueForm form : {HipTorqueForm::internal, HipTorqueForm::upper_body}) {
    ModelSpec model = bikebot_model();
    model.hip_torque = form;
    const BikebotConstants c = bikebot_constants(model);
    const BikebotState rate = bikebot_derivative<double>(c, generic_state(), generic_input());
    const BikebotState mirror = bikebot_derivative<double>(c, BikebotState(-generic_state()),
                                                           BikebotInput(-generic_input()));
    EXPECT_TRUE(matrices_near(mirror, -rate, 1e-14, Compare::relative));
    EXPECT_GT(rate.cwiseAbs().minCoeff(), 1e-3);  // every component takes part
  }
}

TEST(Bikebot, SteeringIntoTheLeanRightsTheBikebot) {
  // Positive lean and positive steer are to the same side ([W] Fig 2): steering right turns
  // right, and the centrifugal and trail torques roll the bikebot left.
  const BikebotConstants c = bikebot_constants(bikebot_model());
  const BikebotState rate =
      bikebot_derivative<double>(c, BikebotState::Zero(), BikebotInput{0.1, 0.0, 0.0});
  EXPECT_LT(rate(2), 0.0);
  // And gravity tips a lean further over.
  const BikebotState fall =
      bikebot_derivative<double>(c, BikebotState{0.1, 0.0, 0.0, 0.0}, BikebotInput::Zero());
  EXPECT_GT(fall(2), 0.0);
}

class BikebotJacobianTest : public ::testing::TestWithParam<HipTorqueForm> {};

TEST_P(BikebotJacobianTest, EqualsCentralFiniteDifferences) {
  ModelSpec model = bikebot_model(2.3);
  model.hip_torque = GetParam();
  const BikebotConstants c = bikebot_constants(model);
  const BikebotState x = generic_state();
  const BikebotInput w = generic_input();
  const BikebotJacobian exact = bikebot_jacobian(c, x, w);
  Eigen::Matrix<double, 4, 4> A;
  Eigen::Matrix<double, 4, 3> B;
  const double step = 1e-6;
  for (int j = 0; j < 4; ++j) {
    BikebotState plus = x, minus = x;
    plus(j) += step;
    minus(j) -= step;
    A.col(j) = (bikebot_derivative<double>(c, plus, w) - bikebot_derivative<double>(c, minus, w)) /
               (2.0 * step);
  }
  for (int j = 0; j < 3; ++j) {
    BikebotInput plus = w, minus = w;
    plus(j) += step;
    minus(j) -= step;
    B.col(j) = (bikebot_derivative<double>(c, x, plus) - bikebot_derivative<double>(c, x, minus)) /
               (2.0 * step);
  }
  EXPECT_TRUE(matrices_near(exact.A, A, 1e-7, Compare::relative));
  EXPECT_TRUE(matrices_near(exact.B, B, 1e-7, Compare::relative));
  // The derivative value itself is the function's.
  EXPECT_TRUE(
      matrices_near(exact.A.row(0), Eigen::RowVector4d(0, 0, 1, 0), 0.0, Compare::absolute));
}

INSTANTIATE_TEST_SUITE_P(HipTorqueForms, BikebotJacobianTest,
                         ::testing::Values(HipTorqueForm::internal, HipTorqueForm::upper_body));

TEST(Bikebot, LinearisationAtUprightIsTheHandLinearisation) {
  // Written out by hand at q = q' = 0, u_s = u_s' = 0, from the Lagrangian of two bodies in
  // a frame that yaws at psi' = (v cos(eps) / l) u_s about the rear contact:
  //   M0 q'' = g K q - beta u_s' - (v alpha + T) u_s + [0, 1] u_h, with
  //   M0 = [[m_b h_b^2 + J_b + m_h (h_s + h_h)^2 + J_h, m_h (h_h^2 + h_s h_h) + J_h],
  //         [m_h (h_h^2 + h_s h_h) + J_h, m_h h_h^2 + J_h]],
  //   K = [[m_b h_b + m_h (h_s + h_h), m_h h_h], [m_h h_h, m_h h_h]],
  //   beta = (v cos(eps) / l) [m_b l_b h_b + m_h l_s (h_s + h_h), m_h l_s h_h],
  //   alpha = (v cos(eps) / l) [m_b h_b + m_h (h_s + h_h), m_h h_h],
  //   T = [(m_b l_b + m_h l_s) g l_t cos(eps)^2 / l, 0].
  ModelSpec model = bikebot_model(2.1);
  BikebotGeometry& b = model.bikebot;
  b = {1.1, 0.07, 0.3, 30.0, 0.5, 0.35, 2.0, 0.95, 0.28, 44.0, 0.33, 2.5};
  const double g = model.gravity, v = model.speed;
  const double mb = b.mass, hb = b.cog_height, lb = b.cog_forward, Jb = b.roll_inertia;
  const double hs = b.seat_height, ls = b.seat_forward;
  const double mh = b.upper_mass, hh = b.upper_cog, Jh = b.upper_inertia;
  const double yaw = v * std::cos(b.caster) / b.wheelbase;
  Eigen::Matrix2d M0;
  M0 << mb * hb * hb + Jb + mh * (hs + hh) * (hs + hh) + Jh, mh * (hh * hh + hs * hh) + Jh,
      mh * (hh * hh + hs * hh) + Jh, mh * hh * hh + Jh;
  Eigen::Matrix2d K;
  K << mb * hb + mh * (hs + hh), mh * hh, mh * hh, mh * hh;
  const Eigen::Vector2d beta =
      yaw * Eigen::Vector2d(mb * lb * hb + mh * ls * (hs + hh), mh * ls * hh);
  const Eigen::Vector2d alpha = yaw * Eigen::Vector2d(mb * hb + mh * (hs + hh), mh * hh);
  const Eigen::Vector2d trail(
      (mb * lb + mh * ls) * g * b.trail * std::pow(std::cos(b.caster), 2) / b.wheelbase, 0.0);
  const Eigen::Matrix2d inverse = M0.inverse();
  Eigen::Matrix<double, 4, 4> A = Eigen::Matrix<double, 4, 4>::Zero();
  A.topRightCorner<2, 2>().setIdentity();
  A.bottomLeftCorner<2, 2>() = inverse * g * K;
  Eigen::Matrix<double, 4, 3> B = Eigen::Matrix<double, 4, 3>::Zero();
  B.bottomRows<2>().col(0) = -inverse * (v * alpha + trail);
  B.bottomRows<2>().col(1) = -inverse * beta;
  B.bottomRows<2>().col(2) = inverse * Eigen::Vector2d(0.0, 1.0);

  const BikebotJacobian exact =
      bikebot_jacobian(bikebot_constants(model), BikebotState::Zero(), BikebotInput::Zero());
  EXPECT_TRUE(matrices_near(exact.A, A, 1e-12, Compare::relative));
  EXPECT_TRUE(matrices_near(exact.B, B, 1e-12, Compare::relative));
}

TEST(BikebotPlant, IsTheModelInTheTrialsState) {
  const ModelSpec model = bikebot_model();
  const BikebotImposedSteerPlant bikebot(model);
  const BikebotImposedSteerLanes<double> plant(bikebot);
  State x;
  x << 0.12, 0.2, 0.05, -0.4, 0.7, -0.2;  // delta, phi_b, phi_b + phi_h, delta', ...
  const Input z(99.0, 8.0);               // z(0) is not read: the steering is in the state
  const State rate = test::rate(plant, x, z);
  const double cos_delta = std::cos(x(0));
  const BikebotState q{x(1), x(2) - x(1), x(4), x(5) - x(4)};
  const BikebotState expected = bikebot_derivative<double>(
      bikebot_constants(model), q,
      BikebotInput{std::tan(x(0)), x(3) / (cos_delta * cos_delta), z(1)});
  EXPECT_EQ(rate(0), x(3));
  EXPECT_EQ(rate(3), 0.0);
  EXPECT_EQ(rate(1), x(4));
  EXPECT_EQ(rate(2), x(5));
  EXPECT_EQ(rate(4), expected(2));
  EXPECT_EQ(rate(5), expected(2) + expected(3));
}

TEST(BikebotPlant, ImposedSteeringRampsToTheCommandOverTheInterval) {
  const BikebotImposedSteerPlant bikebot(bikebot_model());
  const BikebotImposedSteerLanes<double> plant(bikebot);
  State x;
  x << 0.05, 0.02, 0.01, 0.0, 0.1, 0.0;
  LaneState<double> lanes = test::lanes_of(x);
  BikebotImposedSteerLanes<double>::Cache cache;
  plant.impose_steering(lanes, cache, 0.09, 0.01, test::one_lane);
  x = test::vector_of(lanes);
  EXPECT_DOUBLE_EQ(x(3), 4.0);
  EXPECT_EQ(x(0), 0.05);  // the angle moves with the integration, not at once
  Rk4Lanes<double> rk4(4);
  const State end = test::advance(rk4, plant, x, Input::Zero(), 0.01);
  EXPECT_NEAR(end(0), 0.09, 1e-15);
  EXPECT_EQ(end(3), x(3));
}

}  // namespace
}  // namespace bikeofc::core
