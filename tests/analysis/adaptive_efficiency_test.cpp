// Adaptive placement against a grid on a synthetic window edge: the trials the Psi method
// needs to reach the interval width that a 13-level x 100-trial grid gives (issue 15's
// comparison, on a synthetic psychometric function instead of the SDP).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "bikeofc/analysis/psi_placement.hpp"
#include "bikeofc/analysis/threshold_posterior.hpp"
#include "uniform_draw.hpp"

namespace bikeofc::analysis {
namespace {

TEST(AdaptiveEfficiency, PsiReachesTheGridsIntervalWithFarFewerTrials) {
  constexpr int kRepeats = 20;
  constexpr int kRoundSize = 16;
  // A sharp edge (10% to 90% over a tenth of the range), as the speed window's edges are.
  const PsychometricShape shape{PsychometricLink::logistic, SkidDirection::rising, 0.5};
  const PsychometricCurve truth{shape, 0.43, 44.0, 0.0, 0.0};
  std::vector<double> levels(41);
  for (std::size_t i = 0; i < levels.size(); ++i) levels[i] = i / 40.0;
  const auto grid = std::make_shared<const PsychometricGrid>(shape, ThresholdPrior{}, levels);
  std::mt19937_64 random(15);
  std::vector<double> ratios;
  for (int repeat = 0; repeat < kRepeats; ++repeat) {
    // The grid: 13 levels evenly spaced on the range (the nearest of the candidates), as
    // speed-window.json spaces its speeds, 100 trials each.
    ThresholdPosterior dense(grid);
    for (int g = 0; g < 13; ++g) {
      const std::size_t level = static_cast<std::size_t>(std::lround(g * 40.0 / 12.0));
      std::int64_t skids = 0;
      for (int t = 0; t < 100; ++t)
        skids += uniform(random) < truth.skid_probability(levels[level]);
      dense.observe(level, skids, 100);
    }
    const ThresholdEstimate dense_estimate = dense.estimate(0.95);
    const double width = dense_estimate.upper - dense_estimate.lower;
    ThresholdPosterior adaptive(grid);
    int trials = 0;
    while (trials < 1300) {
      for (const std::size_t level : place_round(adaptive, kRoundSize)) {
        adaptive.observe(level, uniform(random) < truth.skid_probability(levels[level]) ? 1 : 0, 1);
      }
      trials += kRoundSize;
      const ThresholdEstimate estimate = adaptive.estimate(0.95);
      if (estimate.upper - estimate.lower <= width) break;
    }
    ratios.push_back(1300.0 / trials);
  }
  std::sort(ratios.begin(), ratios.end());
  const double median = (ratios[kRepeats / 2 - 1] + ratios[kRepeats / 2]) / 2.0;
  std::printf("grid trials / adaptive trials for the same interval width: median %.1f\n", median);
  RecordProperty("median_ratio", std::to_string(median));
  EXPECT_GE(median, 5.0);  // measured 7.4 with these seeds
}

}  // namespace
}  // namespace bikeofc::analysis
