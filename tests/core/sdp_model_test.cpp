// The nonlinear SDP checked against analytic identities (MODEL.md section 1).

#include "sdp_model.hpp"

#include <gtest/gtest.h>

#include <unsupported/Eigen/AutoDiff>

#include "linearisation.hpp"
#include "test_support.hpp"
#include "width_one.hpp"

namespace bikeofc::core {
namespace {

using test::Compare;
using test::matrices_near;
using State = test::Vector6;
using Input = Eigen::Vector2d;

// The pendulum with damping, inputs and base acceleration removed (speed 0), springs kept.
struct UnforcedPendulum {
  SdpConstants constants;
  LaneState<double> derivative(const LaneState<double>& x, const LaneInput<double>& z,
                               const ActiveLanes<double>&) const {
    LaneState<double> rate;
    sdp_rates<double>(constants, x, z, sdp_trig_of_angles<double>(constants, x[0], x[1], x[2]),
                      rate);
    return rate;
  }
};

TEST(SteeredDoublePendulum, UnforcedUndampedPendulumConservesEnergy) {
  ModelSpec model;
  SdpConstants c = sdp_constants(model, 0.0);
  c.steer_damping = 0.0;
  c.hip_damping = 0.0;
  UnforcedPendulum plant{c};
  State x;
  x << 0.3, 0.4, -0.5, 1.0, -0.8, 1.5;  // a large, energetic swing
  const double initial = sdp_energy(c, x);
  DormandPrinceLanes<double> integrator(1e-12, 1e-14);
  double worst = 0.0;
  for (int k = 0; k < 500; ++k) {  // 10 s in 20 ms intervals
    x = test::advance(integrator, plant, x, Input::Zero(), 0.02);
    worst = std::max(worst, std::abs(sdp_energy(c, x) - initial) / std::abs(initial));
  }
  EXPECT_LT(worst, 1e-8);
  // And the check has teeth: with the hip damper on, energy is lost.
  c.hip_damping = 0.66;
  UnforcedPendulum damped{c};
  State y;
  y << 0.3, 0.4, -0.5, 1.0, -0.8, 1.5;
  for (int k = 0; k < 50; ++k) y = test::advance(integrator, damped, y, Input::Zero(), 0.02);
  EXPECT_LT(sdp_energy(c, y), initial - 1e-3);
}

class SdpJacobian
    : public ::testing::TestWithParam<std::tuple<DampingConvention, HipTorqueForm, SlipAngleForm>> {
};

TEST_P(SdpJacobian, EqualsCentralFiniteDifferences) {
  ModelSpec model;
  std::tie(model.joints.damping, model.hip_torque, model.slip_angle) = GetParam();
  const LinearStateSpace exact = linearise(model, 4.3);
  const SdpConstants c = sdp_constants(model, 4.3);
  Eigen::Matrix<double, 6, 8> numeric;
  const double step = 1e-6;
  for (int j = 0; j < 8; ++j) {
    State x_plus = State::Zero(), x_minus = State::Zero();
    Input z_plus = Input::Zero(), z_minus = Input::Zero();
    if (j < 6) {
      x_plus(j) = step;
      x_minus(j) = -step;
    } else {
      z_plus(j - 6) = step;
      z_minus(j - 6) = -step;
    }
    numeric.col(j) =
        (sdp_derivative<double>(c, x_plus, z_plus) - sdp_derivative<double>(c, x_minus, z_minus)) /
        (2 * step);
  }
  EXPECT_TRUE(matrices_near(exact.A, numeric.leftCols<6>(), 1e-6, Compare::relative));
  EXPECT_TRUE(matrices_near(exact.B, numeric.rightCols<2>(), 1e-6, Compare::relative));
}

INSTANTIATE_TEST_SUITE_P(
    AllConventions, SdpJacobian,
    ::testing::Combine(::testing::Values(DampingConvention::literal, DampingConvention::critical),
                       ::testing::Values(HipTorqueForm::internal, HipTorqueForm::upper_body),
                       ::testing::Values(SlipAngleForm::linear, SlipAngleForm::exact)),
    [](const auto& info) {
      return std::string(to_string(std::get<0>(info.param))) + "_" +
             to_string(std::get<1>(info.param)) + "_" + to_string(std::get<2>(info.param));
    });

TEST(SteeredDoublePendulum, JacobianIsTakenAwayFromUprightToo) {
  // Automatic differentiation at a non-trivial state, against central differences.
  ModelSpec model;
  const SdpConstants c = sdp_constants(model, 4.3);
  State x0;
  x0 << 0.1, 0.2, -0.1, 0.3, -0.2, 0.4;
  const Input z0(1.0, -2.0);
  const double step = 1e-6;
  for (int j = 0; j < 6; ++j) {
    State plus = x0, minus = x0;
    plus(j) += step;
    minus(j) -= step;
    const State numeric =
        (sdp_derivative<double>(c, plus, z0) - sdp_derivative<double>(c, minus, z0)) / (2 * step);
    using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
    Eigen::Matrix<Dual, 6, 1> xd;
    for (int i = 0; i < 6; ++i) xd(i) = Dual(x0(i), 6, i);
    const Eigen::Matrix<Dual, 2, 1> zd(Dual(z0(0), Eigen::Matrix<double, 6, 1>::Zero()),
                                       Dual(z0(1), Eigen::Matrix<double, 6, 1>::Zero()));
    const auto rate = sdp_derivative<Dual>(c, xd, zd);
    State exact;
    for (int i = 0; i < 6; ++i) exact(i) = rate(i).derivatives()(j);
    EXPECT_TRUE(matrices_near(exact, numeric, 1e-6, Compare::relative)) << "column " << j;
  }
}

TEST(SteeredDoublePendulum, CombinedCogLeanLinearisesToPublishedWeights) {
  const SdpConstants c = sdp_constants(ModelSpec{}, 4.3);
  const double step = 1e-7;
  const double weight1 = (c.cog.lean(step, 0.0) - c.cog.lean(-step, 0.0)) / (2 * step);
  const double weight2 = (c.cog.lean(0.0, step) - c.cog.lean(0.0, -step)) / (2 * step);
  EXPECT_NEAR(weight1, 0.821, 5e-4);
  EXPECT_NEAR(weight2, 0.179, 5e-4);
  EXPECT_NEAR(weight1 + weight2, 1.0, 1e-9);
  EXPECT_NEAR(c.cog.linear_weight_lower(), weight1, 1e-8);
}

TEST(SteeredDoublePendulum, DerivedConstantsMatchModelSpec) {
  const SdpConstants c = sdp_constants(ModelSpec{}, 4.3);
  // MODEL.md section 1's table: I1 = 5.3442, I2 = 2.2031.
  EXPECT_NEAR(c.d5 - 47.0 * 0.375 * 0.375, 2.2031, 1e-4);
  EXPECT_NEAR(c.d3 - 53.0 * 0.55 * 0.55 - 47.0 * 1.1 * 1.1, 5.3442, 1e-4);
  EXPECT_DOUBLE_EQ(c.steer_stiffness, 0.8665 / (0.33 * 0.33));
  EXPECT_DOUBLE_EQ(c.steer_damping, 0.66);  // literal: 2 zeta tau
}

TEST(SteeredDoublePendulum, SlipAngleFormsAgreeForSmallSteerAndDifferForLarge) {
  ModelSpec linear, exact;
  exact.slip_angle = SlipAngleForm::exact;
  const SdpConstants cl = sdp_constants(linear, 4.3), ce = sdp_constants(exact, 4.3);
  EXPECT_NEAR(sdp_curvature(cl, 1e-4), sdp_curvature(ce, 1e-4), 1e-12);
  EXPECT_GT(std::abs(sdp_curvature(cl, 0.8) - sdp_curvature(ce, 0.8)), 1e-3);
  // kappa = tan(delta) cos(beta) / W with beta = atan(w_r tan(delta) / W) exactly.
  const double delta = 0.8;
  EXPECT_NEAR(sdp_curvature(ce, delta),
              std::tan(delta) * std::cos(std::atan(0.3 * std::tan(delta) / 1.02)) / 1.02, 1e-15);
}

}  // namespace
}  // namespace bikeofc::core
