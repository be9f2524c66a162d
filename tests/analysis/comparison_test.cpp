// The comparison intervals against Newcombe's published values and against an independent
// implementation: Wilson limits found as the roots of the score equation by bisection rather
// than by the closed form.

#include "bikeofc/analysis/comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

namespace bikeofc::analysis {
namespace {

constexpr double z95 = 1.959963984540054;

// The Wilson limits as the two p with |x/n - p| = z sqrt(p (1 - p) / n), by bisection.
Interval wilson_by_bisection(std::int64_t x, std::int64_t n, double z) {
  const double phat = static_cast<double>(x) / static_cast<double>(n);
  auto excess = [&](double p) {
    return std::abs(phat - p) - z * std::sqrt(p * (1.0 - p) / static_cast<double>(n));
  };
  auto root = [&](double inside, double outside) {
    for (int i = 0; i < 200; ++i) {
      const double middle = 0.5 * (inside + outside);
      (excess(middle) <= 0.0 ? inside : outside) = middle;
    }
    return 0.5 * (inside + outside);
  };
  return {x == 0 ? 0.0 : root(phat, 0.0), x == n ? 1.0 : root(phat, 1.0)};
}

// Newcombe's method 10 for paired data written from the paper's definitions.
Interval paired_reference(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d) {
  const std::int64_t n = a + b + c + d;
  const double p1 = double(a + b) / double(n), p2 = double(a + c) / double(n);
  const Interval w1 = wilson_by_bisection(a + b, n, z95), w2 = wilson_by_bisection(a + c, n, z95);
  const double e = a + b, f = c + d, g = a + c, h = b + d;
  const double phi =
      e * f * g * h == 0 ? 0.0 : (double(a) * d - double(b) * c) / std::sqrt(e * f * g * h);
  const double dl1 = p1 - w1.low, du1 = w1.high - p1, dl2 = p2 - w2.low, du2 = w2.high - p2;
  return {p1 - p2 - std::sqrt(dl1 * dl1 - 2 * phi * dl1 * du2 + du2 * du2),
          p1 - p2 + std::sqrt(du1 * du1 - 2 * phi * du1 * dl2 + dl2 * dl2)};
}

// The moments that Welch's interval takes, by hand: 1..4 have mean 5/2 and variance
// (9 + 1 + 1 + 9) / 4 / 3 = 5/3; one value has no spread, none has no count.
TEST(Comparison, SampleMomentsAreTheMeanAndTheUnbiasedVariance) {
  const std::vector<double> values{1.0, 2.0, 3.0, 4.0};
  const SampleMoments m = sample_moments(values);
  EXPECT_EQ(m.count, 4);
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_DOUBLE_EQ(m.variance, 5.0 / 3.0);
  const std::vector<double> one{7.0};
  EXPECT_EQ(sample_moments(one).variance, 0.0);
  EXPECT_EQ(sample_moments(one).mean, 7.0);
  EXPECT_EQ(sample_moments(std::span<const double>{}).count, 0);
}

TEST(Comparison, WilsonIntervalIsTheScoreEquationsRoots) {
  for (auto [x, n] : {std::pair{0, 10}, {3, 10}, {56, 70}, {999, 1000}, {5000, 10000}}) {
    const Interval closed = wilson_interval(x, n, z95);
    const Interval roots = wilson_by_bisection(x, n, z95);
    EXPECT_NEAR(closed.low, roots.low, 1e-12) << x << "/" << n;
    EXPECT_NEAR(closed.high, roots.high, 1e-12) << x << "/" << n;
  }
}

// Newcombe (1998), Stat Med 17:873, Table II, method 10.
TEST(Comparison, UnpairedIntervalIsNewcombesPublishedOne) {
  const Interval a = newcombe_unpaired_difference(56, 70, 48, 80, z95);
  EXPECT_NEAR(a.low, 0.0524, 5e-5);
  EXPECT_NEAR(a.high, 0.3339, 5e-5);
  const Interval b = newcombe_unpaired_difference(9, 10, 3, 10, z95);
  EXPECT_NEAR(b.low, 0.1705, 5e-5);
  EXPECT_NEAR(b.high, 0.8090, 5e-5);
}

TEST(Comparison, PairedIntervalMatchesAnIndependentImplementation) {
  for (auto [a, b, c, d] : {std::array{36, 12, 2, 0},
                            {1, 1, 7, 12},
                            {10, 3, 1, 86},
                            {0, 0, 0, 50},
                            {40, 0, 0, 60},
                            {120, 35, 14, 831}}) {
    const Interval got = newcombe_paired_difference({a, b, c, d}, z95);
    const Interval want = paired_reference(a, b, c, d);
    EXPECT_NEAR(got.low, std::max(want.low, -1.0), 1e-10) << a << " " << b << " " << c << " " << d;
    EXPECT_NEAR(got.high, std::min(want.high, 1.0), 1e-10) << a << " " << b << " " << c << " " << d;
  }
}

// With an empty margin phi is 0, and the paired interval is the unpaired one of the same
// proportions: one identity between the two formulas.
TEST(Comparison, PairedIntervalWithoutCorrelationIsTheUnpairedOne) {
  const Interval paired = newcombe_paired_difference({0, 7, 0, 93}, z95);  // p2 = 0
  const Interval unpaired = newcombe_unpaired_difference(7, 100, 0, 100, z95);
  EXPECT_DOUBLE_EQ(paired.low, unpaired.low);
  EXPECT_DOUBLE_EQ(paired.high, unpaired.high);
}

// The point of pairing: outcomes that agree trial by trial give a much narrower interval than
// the same proportions from independent samples.
TEST(Comparison, CorrelatedPairsNarrowTheInterval) {
  const Interval paired = newcombe_paired_difference({30, 10, 2, 158}, z95);  // 20% vs 16%
  const Interval unpaired = newcombe_unpaired_difference(40, 200, 32, 200, z95);
  EXPECT_LT(paired.high - paired.low, 0.6 * (unpaired.high - unpaired.low));
  EXPECT_GT(paired.low, 0.0);  // 10 against 2 discordant pairs: a real difference
  EXPECT_LT(unpaired.low, 0.0);
}

TEST(Comparison, McNemarExactPValue) {
  EXPECT_NEAR(mcnemar_exact_p(12, 2), 2.0 * 106.0 / 16384.0, 1e-15);
  EXPECT_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_EQ(mcnemar_exact_p(5, 5), 1.0);
}

TEST(Comparison, MeanDifferences) {
  const std::vector<double> a{1.0, 2.0, 3.0, 4.0, 5.0};
  const std::vector<double> b{1.1, 2.3, 2.9, 4.2, 5.5};
  // Differences -0.1, -0.3, 0.1, -0.2, -0.5: mean -0.2, sd sqrt(0.05), t(0.975, 4) = 2.7764451.
  const MeanDifference paired = paired_mean_difference(a, b, 0.95);
  EXPECT_NEAR(paired.difference, -0.2, 1e-15);
  EXPECT_NEAR(paired.interval.high - paired.difference, 2.7764451051977987 * std::sqrt(0.05 / 5),
              1e-12);
  EXPECT_EQ(paired.degrees_of_freedom, 4.0);
  // Welch on the same numbers: sample variances 2.5 and 2.9, df from Welch-Satterthwaite.
  const MeanDifference welch = welch_mean_difference(a, b, 0.95);
  const double va = 2.5 / 5, vb = 2.9 / 5;  // sample variances of a and b over n
  EXPECT_NEAR(welch.difference, -0.2, 1e-15);
  EXPECT_NEAR(welch.degrees_of_freedom, (va + vb) * (va + vb) / (va * va / 4 + vb * vb / 4), 1e-12);
  EXPECT_GT(welch.interval.high - welch.interval.low,
            5 * (paired.interval.high - paired.interval.low));
}

}  // namespace
}  // namespace bikeofc::analysis
