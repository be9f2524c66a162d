// Quantiles and tail probabilities against values computed to 30 digits with mpmath (the
// t quantile as the root of its regularised incomplete beta CDF) and exact binomial sums.

#include "bikeofc/analysis/distributions.hpp"

#include <gtest/gtest.h>

namespace bikeofc::analysis {
namespace {

TEST(Distributions, NormalQuantileMatchesTables) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.995), 2.5758293035489004, 1e-14);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(0.01), -2.3263478740408408, 1e-13);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-11);
}

TEST(Distributions, StudentTQuantileMatchesTables) {
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706204736174693, 1e-11);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.302652729749462, 1e-13);
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.228138851986274, 1e-13);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.042272456301238, 1e-13);
  EXPECT_NEAR(student_t_quantile(0.025, 30), -2.042272456301238, 1e-13);
  EXPECT_NEAR(student_t_quantile(0.995, 4.5), 4.272823993011292, 1e-12);
  EXPECT_NEAR(student_t_quantile(0.995, 5), 4.032142983555227, 1e-12);
  // Huge df, where the expansion takes over, on both sides of the switch.
  EXPECT_NEAR(student_t_quantile(0.975, 1e9), 1.959963986912325, 1e-14);
  EXPECT_NEAR(student_t_quantile(0.975, 1e5), 1.959987707534609, 1e-14);
  EXPECT_NEAR(student_t_quantile(0.975, 99999), 1.959987707771844, 1e-9);
  EXPECT_NEAR(student_t_cdf(student_t_quantile(0.9, 7.0), 7.0), 0.9, 1e-14);
}

TEST(Distributions, BinomialHalfCdfIsTheExactSum) {
  EXPECT_NEAR(binomial_half_cdf(3, 10), 176.0 / 1024.0, 1e-15);
  EXPECT_NEAR(binomial_half_cdf(0, 1), 0.5, 1e-15);
  EXPECT_EQ(binomial_half_cdf(5, 5), 1.0);
  // The symmetry P(X <= k) + P(X <= n - k - 1) = 1 at a large n.
  EXPECT_NEAR(binomial_half_cdf(499'000, 1'000'000) + binomial_half_cdf(500'999, 1'000'000), 1.0,
              1e-12);
}

}  // namespace
}  // namespace bikeofc::analysis
