// Summary blocks ("store": "summary", core/trial_summary.hpp) against the trials they
// summarise: exact counts and bitmaps, block cuts at multiples of 64 whatever the run's
// start, and Welford's moments against the two-pass ones of the same values.

#include "bikeofc/core/trial_summary.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <vector>

namespace bikeofc::core {
namespace {

// Trials with a skid about every fifth, a fall about every third skid, and measures spread
// as real ones are (a mean far above the spread, where a one-pass sum of squares cancels).
std::vector<TrialResult> random_trials(std::size_t count, bool bikebot, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<TrialResult> trials(count);
  for (TrialResult& t : trials) {
    t.skid = unit(random) < 0.2;
    t.fell = t.skid && unit(random) < 0.3;
    if (t.skid) t.skid_time = 0.02 * std::ceil(unit(random) * 3000.0);
    t.rms_cog_lean = 0.01 + 1e-4 * unit(random);
    t.max_curvature = 0.1 + 0.05 * unit(random);
    t.max_steer_rate = 1.0 + unit(random);
    t.rms_steer = 0.1 * unit(random);
    t.rms_upper_lean = 0.02 * unit(random);
    if (bikebot) t.balance_metric = 150.0 + 10.0 * unit(random);
    t.intervals = 3000;
  }
  return trials;
}

struct TwoPass {
  std::int64_t count = 0;
  double mean = 0.0, m2 = 0.0, min = 0.0, max = 0.0;
};

template <class Take>
TwoPass two_pass(const std::vector<TrialResult>& trials, std::size_t begin, std::size_t end,
                 Take take) {
  std::vector<double> values;
  for (std::size_t i = begin; i < end; ++i) {
    if (auto value = take(trials[i])) values.push_back(*value);
  }
  TwoPass out;
  out.count = static_cast<std::int64_t>(values.size());
  if (values.empty()) return out;
  double sum = 0.0;
  out.min = out.max = values[0];
  for (double v : values) {
    sum += v;
    out.min = std::min(out.min, v);
    out.max = std::max(out.max, v);
  }
  out.mean = sum / static_cast<double>(values.size());
  for (double v : values) out.m2 += (v - out.mean) * (v - out.mean);
  return out;
}

void expect_moments(const MeasureMoments& m, const TwoPass& truth, const char* name) {
  SCOPED_TRACE(name);
  EXPECT_EQ(m.count, truth.count);
  EXPECT_EQ(m.min, truth.min);
  EXPECT_EQ(m.max, truth.max);
  EXPECT_NEAR(m.mean, truth.mean, 1e-14 * std::abs(truth.mean));
  EXPECT_NEAR(m.m2, truth.m2, 1e-10 * truth.m2 + 1e-300);
}

TEST(TrialSummary, BlocksHoldTheirTrialsCountsBitmapsAndMoments) {
  const std::vector<TrialResult> trials = random_trials(150, /*bikebot=*/true, 7);
  const std::vector<double> seconds(trials.size(), 0.25);
  const auto blocks = summarize_trials(0, trials, seconds);
  ASSERT_EQ(blocks.size(), 3u);  // 64 + 64 + 22
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const TrialBlockSummary& block = blocks[b];
    const std::size_t begin = 64 * b, end = std::min<std::size_t>(begin + 64, trials.size());
    EXPECT_EQ(block.first_trial, static_cast<std::int64_t>(begin));
    EXPECT_EQ(block.trials, static_cast<std::int32_t>(end - begin));
    std::int32_t skids = 0, falls = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const bool skid_bit = ((block.skid_bits >> (i - begin)) & 1U) != 0;
      const bool fell_bit = ((block.fell_bits >> (i - begin)) & 1U) != 0;
      EXPECT_EQ(skid_bit, trials[i].skid) << "trial " << i;
      EXPECT_EQ(fell_bit, trials[i].fell) << "trial " << i;
      skids += trials[i].skid;
      falls += trials[i].fell;
    }
    EXPECT_EQ(block.skids, skids);
    EXPECT_EQ(block.falls, falls);
    EXPECT_EQ(std::popcount(block.skid_bits), skids);
    EXPECT_DOUBLE_EQ(block.run_seconds, 0.25 * static_cast<double>(end - begin));
    auto steady = [](double TrialResult::*member) {
      return [member](const TrialResult& t) {
        return t.skid ? std::nullopt : std::optional<double>(t.*member);
      };
    };
    expect_moments(block.rms_cog_lean,
                   two_pass(trials, begin, end, steady(&TrialResult::rms_cog_lean)),
                   "rms_cog_lean");
    expect_moments(block.max_curvature,
                   two_pass(trials, begin, end, steady(&TrialResult::max_curvature)),
                   "max_curvature");
    expect_moments(block.max_steer_rate,
                   two_pass(trials, begin, end, steady(&TrialResult::max_steer_rate)),
                   "max_steer_rate");
    expect_moments(block.rms_steer, two_pass(trials, begin, end, steady(&TrialResult::rms_steer)),
                   "rms_steer");
    expect_moments(block.rms_upper_lean,
                   two_pass(trials, begin, end, steady(&TrialResult::rms_upper_lean)),
                   "rms_upper_lean");
    expect_moments(block.skid_time,
                   two_pass(trials, begin, end, [](const TrialResult& t) { return t.skid_time; }),
                   "skid_time");
    expect_moments(
        block.balance_metric,
        two_pass(trials, begin, end, [](const TrialResult& t) { return t.balance_metric; }),
        "balance_metric");
  }
}

// What makes a summary independent of the job size: a run cut anywhere at a block start
// gives the same blocks, bit for bit, as the whole point in one run.
TEST(TrialSummary, BlocksAreTheSameBitsWhateverRunsTheTrialsCameIn) {
  const std::vector<TrialResult> trials = random_trials(300, /*bikebot=*/false, 11);
  const std::vector<double> seconds(trials.size(), 0.5);
  const auto whole = summarize_trials(0, trials, seconds);
  std::vector<TrialBlockSummary> pieces;
  for (std::size_t start : {0u, 128u, 192u}) {
    const std::size_t end = start == 0 ? 128 : start == 128 ? 192 : trials.size();
    const auto part = summarize_trials(static_cast<std::int64_t>(start),
                                       std::span(trials).subspan(start, end - start),
                                       std::span(seconds).subspan(start, end - start));
    pieces.insert(pieces.end(), part.begin(), part.end());
  }
  EXPECT_EQ(pieces, whole);
  // Without a balance metric (not the bikebot), its moments are empty.
  for (const auto& block : whole) EXPECT_EQ(block.balance_metric, MeasureMoments{});
}

TEST(TrialSummary, ARunStartingInsideABlockEndsItsFirstBlockAtTheNextMultipleOf64) {
  const std::vector<TrialResult> trials = random_trials(80, false, 3);
  const std::vector<double> seconds(trials.size(), 0.1);
  const auto blocks = summarize_trials(40, trials, seconds);
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].first_trial, 40);
  EXPECT_EQ(blocks[0].trials, 24);  // 40..63
  EXPECT_EQ(blocks[1].first_trial, 64);
  EXPECT_EQ(blocks[1].trials, 56);
  EXPECT_EQ(block_start(40), 0);
  EXPECT_EQ(block_start(64), 64);
}

TEST(TrialSummary, OneValueHasNoSpreadAndEmptyMomentsAreZero) {
  MeasureMoments m;
  EXPECT_EQ(m, MeasureMoments{});
  m.add(0.3);
  EXPECT_EQ(m.count, 1);
  EXPECT_EQ(m.mean, 0.3);
  EXPECT_EQ(m.m2, 0.0);
  EXPECT_EQ(m.min, 0.3);
  EXPECT_EQ(m.max, 0.3);
}

}  // namespace
}  // namespace bikeofc::core
