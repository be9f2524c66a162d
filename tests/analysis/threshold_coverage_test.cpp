// The acceptance test of issue 15: on a synthetic psychometric function with a known
// threshold, the nominal 95% interval of an adaptive run covers the truth in 93-97% of runs.
// Each run draws its truth from the prior (threshold uniform over the range, slope and lapse
// among the grid's values), so that a correct posterior is calibrated by construction and an
// error in the likelihood, the grid or the quantiles shows as a coverage off 95%; it places
// rounds by the Psi method and simulates the Bernoulli outcomes from a fixed seed.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "bikeofc/analysis/psi_placement.hpp"
#include "bikeofc/analysis/threshold_posterior.hpp"
#include "uniform_draw.hpp"

namespace bikeofc::analysis {
namespace {

struct CoverageCase {
  SkidDirection direction;
  double target;
};

class ThresholdCoverage : public ::testing::TestWithParam<CoverageCase> {};

TEST_P(ThresholdCoverage, NominalNinetyFivePercentIntervalCoversTheTruth) {
  constexpr int kRuns = 400;
  constexpr int kRounds = 12;
  constexpr int kRoundSize = 8;
  std::vector<double> levels(41);
  for (std::size_t i = 0; i < levels.size(); ++i) levels[i] = i / 40.0;
  const ThresholdPrior prior{.threshold_points = 100,
                             .slope_min = 4.0,
                             .slope_max = 100.0,
                             .slope_points = 8,
                             .lapse_max = 0.02,
                             .lapse_points = 2};
  const auto grid = std::make_shared<const PsychometricGrid>(
      PsychometricShape{PsychometricLink::logistic, GetParam().direction, GetParam().target}, prior,
      levels);
  std::mt19937_64 random(20261217);
  int covered = 0;
  for (int run = 0; run < kRuns; ++run) {
    const auto pick = [&](std::size_t count) {
      return static_cast<std::size_t>(uniform(random) * static_cast<double>(count));
    };
    const std::size_t block = grid->points_per_threshold();
    const std::size_t point = pick(block);  // a (slope, lapse) of the first threshold cell
    const PsychometricCurve truth{grid->shape(), uniform(random), grid->slope(point),
                                  grid->lapse(point), grid->lapse(point)};
    ThresholdPosterior posterior(grid);
    for (int round = 0; round < kRounds; ++round) {
      for (const std::size_t level : place_round(posterior, kRoundSize)) {
        const bool skid = uniform(random) < truth.skid_probability(levels[level]);
        posterior.observe(level, skid ? 1 : 0, 1);
      }
    }
    const ThresholdEstimate estimate = posterior.estimate(0.95);
    if (estimate.lower <= truth.threshold && truth.threshold <= estimate.upper) ++covered;
  }
  const double coverage = static_cast<double>(covered) / kRuns;
  RecordProperty("coverage", std::to_string(coverage));
  std::printf("coverage %.4f\n", coverage);
  EXPECT_GE(coverage, 0.93);
  EXPECT_LE(coverage, 0.97);
}

INSTANTIATE_TEST_SUITE_P(Targets, ThresholdCoverage,
                         ::testing::Values(CoverageCase{SkidDirection::rising, 0.5},
                                           CoverageCase{SkidDirection::rising, 0.05},
                                           CoverageCase{SkidDirection::falling, 0.05}));

}  // namespace
}  // namespace bikeofc::analysis
