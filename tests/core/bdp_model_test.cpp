// The BDP against the reference values of tests/reference/bdp_parameters.json.

#include "bdp_model.hpp"

#include <gtest/gtest.h>

#include "plant.hpp"
#include "test_support.hpp"

namespace bikeofc::core {
namespace {

using test::Compare;
using test::matrices_near;
using test::matrix_from_json;

TEST(BenchmarkDoublePendulum, MatricesMatchReferenceValues) {
  const nlohmann::json ref = test::reference(
      "bdp_parameters.json")["reference_values_at_v_4.3_literal_damping_hip_torque_on_phi2_only"];
  ModelSpec model;
  model.kind = ModelKind::bdp;
  model.hip_torque = HipTorqueForm::upper_body;
  const BdpMatrices m = bdp_matrices(model, 4.3);
  EXPECT_TRUE(matrices_near(m.M, matrix_from_json(ref["M"]), 1e-10, Compare::absolute));
  EXPECT_TRUE(matrices_near(m.C, matrix_from_json(ref["C"]), 1e-10, Compare::absolute));
  EXPECT_TRUE(matrices_near(m.K, matrix_from_json(ref["K"]), 1e-10, Compare::absolute));
  EXPECT_TRUE(matrices_near(m.F, matrix_from_json(ref["F"]), 0.0, Compare::absolute));
}

TEST(BenchmarkDoublePendulum, DoublePendulumTermsMatchReference) {
  const nlohmann::json ref =
      test::reference("bdp_parameters.json")["double_pendulum_terms_order_delta_phi1_phi2"];
  ModelSpec model;
  model.kind = ModelKind::bdp;
  model.joints.time_constant = 1e300;  // no joint springs: K is the benchmark plus gravity
  const BdpMatrices with_upper = bdp_matrices(model, 0.0);
  ModelSpec without = model;
  without.bdp.upper_mass = 0.0;
  const BdpMatrices bare = bdp_matrices(without, 0.0);
  EXPECT_TRUE(matrices_near(with_upper.M - bare.M, matrix_from_json(ref["M_added"]), 1e-12,
                            Compare::absolute));
  EXPECT_TRUE(matrices_near(with_upper.K - bare.K, matrix_from_json(ref["K_added"]), 1e-10,
                            Compare::absolute));
}

TEST(BenchmarkDoublePendulum, InternalHipTorqueActsEquallyAndOppositely) {
  ModelSpec model;
  model.kind = ModelKind::bdp;
  const BdpMatrices m = bdp_matrices(model, 4.3);
  EXPECT_EQ(m.F(1, 1), -1.0);
  EXPECT_EQ(m.F(2, 1), 1.0);
  EXPECT_EQ(m.F(0, 1), 0.0);
}

TEST(BenchmarkDoublePendulum, StateSpaceReproducesSecondOrderForm) {
  ModelSpec model;
  model.kind = ModelKind::bdp;
  const BdpMatrices m = bdp_matrices(model, 4.3);
  const LinearStateSpace ss = bdp_state_space(model, 4.3);
  // M q'' + C q' + K q = F z must hold for q'' taken from the first-order form.
  Eigen::Matrix<double, 6, 1> x;
  x << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6;
  const Eigen::Vector2d z(0.7, -0.8);
  const Eigen::Matrix<double, 6, 1> rate = ss.A * x + ss.B * z;
  const Eigen::Vector3d residual =
      m.M * rate.tail<3>() + m.C * x.tail<3>() + m.K * x.head<3>() - m.F * z;
  EXPECT_LT(residual.norm(), 1e-12);
  EXPECT_TRUE(matrices_near(rate.head<3>(), x.tail<3>(), 0.0, Compare::absolute));
}

TEST(BenchmarkDoublePendulum, CombinedCogLeanIsDominatedByLowerBody) {
  // The BDP's lower body is the benchmark's parts (53.25 kg at 0.54 m): the CoG weights come
  // out close to the SDP's 0.821 / 0.179.
  const CombinedCog cog = bdp_combined_cog(BdpGeometry{});
  EXPECT_NEAR(cog.m1, 53.25, 1e-12);
  EXPECT_NEAR(cog.linear_weight_lower(), 0.821, 2e-3);
}

TEST(BenchmarkDoublePendulum, CurvatureIncludesSteerAxisTiltAndLean) {
  ModelSpec model;
  model.kind = ModelKind::bdp;
  const double delta = 0.1, phi1 = 0.2;
  const double expected = std::tan(delta) * std::cos(0.3 * delta / 1.02) / 1.02 *
                          std::cos(std::numbers::pi / 10) / std::cos(phi1);
  EXPECT_NEAR(bdp_curvature(model, delta, phi1), expected, 1e-15);
}

}  // namespace
}  // namespace bikeofc::core
