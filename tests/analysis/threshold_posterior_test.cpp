// The threshold posterior and the Psi placement: counts alone decide the posterior, data move
// it to the truth, and a round's levels straddle the threshold.

#include "bikeofc/analysis/threshold_posterior.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "bikeofc/analysis/psi_placement.hpp"

namespace bikeofc::analysis {
namespace {

std::vector<double> even_levels(int count) {
  std::vector<double> levels(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) levels[static_cast<std::size_t>(i)] = i / (count - 1.0);
  return levels;
}

std::shared_ptr<const PsychometricGrid> small_grid(SkidDirection direction) {
  return std::make_shared<const PsychometricGrid>(
      PsychometricShape{PsychometricLink::logistic, direction, 0.5},
      ThresholdPrior{.threshold_points = 100, .slope_points = 8, .lapse_points = 2},
      even_levels(21));
}

TEST(ThresholdPosterior, DependsOnCountsNotOrder) {
  const auto grid = small_grid(SkidDirection::rising);
  ThresholdPosterior split(grid);
  split.observe(3, 1, 4);
  split.observe(12, 3, 5);
  split.observe(3, 0, 2);
  ThresholdPosterior pooled(grid);
  pooled.observe(12, 3, 5);
  pooled.observe(3, 1, 6);
  const ThresholdEstimate a = split.estimate(0.95);
  const ThresholdEstimate b = pooled.estimate(0.95);
  EXPECT_NEAR(a.threshold, b.threshold, 1e-12);
  EXPECT_NEAR(a.lower, b.lower, 1e-12);
  EXPECT_NEAR(a.upper, b.upper, 1e-12);
}

TEST(ThresholdPosterior, PriorIsUniformOverTheRange) {
  ThresholdPosterior posterior(small_grid(SkidDirection::rising));
  const ThresholdEstimate estimate = posterior.estimate(0.9);
  EXPECT_NEAR(estimate.threshold, 0.5, 1e-12);
  EXPECT_NEAR(estimate.lower, 0.05, 1e-12);
  EXPECT_NEAR(estimate.upper, 0.95, 1e-12);
  const std::vector<double> marginal = posterior.threshold_marginal();
  EXPECT_NEAR(std::accumulate(marginal.begin(), marginal.end(), 0.0), 1.0, 1e-12);
}

TEST(ThresholdPosterior, ManyTrialsNarrowTheIntervalAroundTheTruth) {
  for (const SkidDirection direction : {SkidDirection::rising, SkidDirection::falling}) {
    const auto grid = small_grid(direction);
    const PsychometricCurve truth{grid->shape(), 0.62, 20.0, 0.0, 0.0};
    ThresholdPosterior posterior(grid);
    // Expected counts of 400 trials per level, rounded: data without sampling noise.
    for (std::size_t level = 0; level < grid->levels().size(); ++level) {
      const double p = truth.skid_probability(grid->levels()[level]);
      posterior.observe(level, static_cast<std::int64_t>(std::lround(400 * p)), 400);
    }
    const ThresholdEstimate estimate = posterior.estimate(0.95);
    EXPECT_NEAR(estimate.threshold, 0.62, 0.01);
    EXPECT_LT(estimate.lower, 0.62);
    EXPECT_GT(estimate.upper, 0.62);
    EXPECT_LT(estimate.upper - estimate.lower, 0.05);
    EXPECT_NEAR(estimate.curve.slope, 20.0, 5.0);
  }
}

TEST(PsiPlacement, RoundStraddlesAKnownThreshold) {
  const auto grid = small_grid(SkidDirection::rising);
  ThresholdPosterior posterior(grid);
  // 20 trials each at the range's ends and middle: no skid at 0, half at 0.5, all at 1.
  posterior.observe(0, 0, 20);
  posterior.observe(10, 10, 20);
  posterior.observe(20, 20, 20);
  const std::vector<std::size_t> round = place_round(posterior, 8);
  ASSERT_EQ(round.size(), 8u);
  for (const std::size_t level : round) {
    EXPECT_GE(grid->levels()[level], 0.2);
    EXPECT_LE(grid->levels()[level], 0.8);
  }
  // The fantasised outcomes spread the round over more than one level.
  EXPECT_NE(*std::min_element(round.begin(), round.end()),
            *std::max_element(round.begin(), round.end()));
  EXPECT_EQ(round, place_round(posterior, 8));
}

TEST(ThresholdPrior, ErrorsNameTheField) {
  EXPECT_NE(ThresholdPrior{.threshold_points = 1}.error()->find("threshold_points"),
            std::string::npos);
  EXPECT_NE(ThresholdPrior{.slope_min = 0.0}.error()->find("slope_min"), std::string::npos);
  EXPECT_NE(ThresholdPrior{.lapse_max = 0.5}.error()->find("lapse_max"), std::string::npos);
  EXPECT_FALSE(ThresholdPrior{}.error().has_value());
}

}  // namespace
}  // namespace bikeofc::analysis
