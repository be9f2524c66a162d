// Common random numbers (TrialSettings::random_numbers): trial k of every point draws the
// noise of (seed, trial), so points with the same parameters give the same trial bit for bit,
// and points that differ see the same noise; the default draws per point, as before.

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <vector>

#include "bikeofc/core/trial.hpp"
#include "test_support.hpp"

namespace bikeofc::core {
namespace {

using test::bits;

PointSpec point_with(RandomNumbers random_numbers) {
  PointSpec spec;
  spec.trial.duration = 10.0;
  spec.controller.noise = NoiseAmplitudes::uniform(0.03);
  spec.trial.random_numbers = random_numbers;
  return spec;
}

TEST(CommonRandomNumbers, TrialKOfTwoPointsWithTheSameParametersIsBitIdentical) {
  const PreparedPoint point = prepare_point(point_with(RandomNumbers::common));
  for (std::uint64_t trial = 0; trial < 4; ++trial) {
    const TrialResult at_3 = run_trial(point, {2023, 3, trial});
    const TrialResult at_7 = run_trial(point, {2023, 7, trial});
    EXPECT_EQ(bits(at_3.rms_cog_lean), bits(at_7.rms_cog_lean)) << trial;
    EXPECT_EQ(bits(at_3.max_curvature), bits(at_7.max_curvature)) << trial;
    EXPECT_EQ(at_3.intervals, at_7.intervals) << trial;
  }
  // Different trials still differ.
  EXPECT_NE(bits(run_trial(point, {2023, 3, 0}).rms_cog_lean),
            bits(run_trial(point, {2023, 3, 1}).rms_cog_lean));
}

TEST(CommonRandomNumbers, IndependentPointsDrawTheirOwnNoiseAsBefore) {
  const PreparedPoint point = prepare_point(point_with(RandomNumbers::independent));
  EXPECT_NE(bits(run_trial(point, {2023, 3, 0}).rms_cog_lean),
            bits(run_trial(point, {2023, 7, 0}).rms_cog_lean));
  EXPECT_EQ(noise_key({1, 2, 3}, RandomNumbers::independent).point, 2u);
  EXPECT_EQ(noise_key({1, 2, 3}, RandomNumbers::common).point,
            noise_key({1, 9, 3}, RandomNumbers::common).point);
}

// Points that differ (here the internal model's speed) see the same noise: the motor noise,
// the input z minus the command -M estimate, is the same at every interval of the traces.
TEST(CommonRandomNumbers, DifferentPointsSeeTheSameNoise) {
  PointSpec slow = point_with(RandomNumbers::common);
  PointSpec fast = slow;
  fast.controller.speed_fraction = 1.1;
  const PreparedPoint a = prepare_point(slow), b = prepare_point(fast);
  std::vector<TraceSample> ta, tb;
  run_trial_traced(a, {5, 0, 2}, ta);
  run_trial_traced(b, {5, 1, 2}, tb);
  ASSERT_GT(std::min(ta.size(), tb.size()), 100u);
  for (std::size_t k = 1; k < 100; ++k) {
    const Eigen::Vector2d noise_a = ta[k].input + a.design().lqr_gain * ta[k].estimate;
    const Eigen::Vector2d noise_b = tb[k].input + b.design().lqr_gain * tb[k].estimate;
    EXPECT_NEAR(noise_a(0), noise_b(0), 1e-12) << k;
    EXPECT_NEAR(noise_a(1), noise_b(1), 1e-12) << k;
  }
}

}  // namespace
}  // namespace bikeofc::core
