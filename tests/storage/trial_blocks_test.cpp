// The trial_blocks table of "store": "summary" experiments (schema version 12): blocks stored
// once, counted as their trials, read back bit for bit, resumed from, and aggregated by
// point_summary as the same trials stored as rows are (counts exact, means and sds within
// 1e-12 relative).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "bikeofc/core/trial_summary.hpp"
#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::make_trial;
using testing_support::query_text;
using testing_support::TemporaryDirectory;

constexpr int kPoints = 3;
constexpr int kTrials = 150;  // blocks of 64, 64 and 22

spec::ExperimentSpec sweep(const char* store) {
  return spec::parse_experiment(
      nlohmann::json{{"name", std::string("store ") + store},
                     {"model", "sdp"},
                     {"trials", kTrials},
                     {"store", store},
                     {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, kPoints}}}}}}});
}

// Trials of varied outcomes: some skid (the last point all of them), some fall.
std::vector<StoredTrial> varied_trials(std::int64_t experiment) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<StoredTrial> rows;
  for (int point = 0; point < kPoints; ++point) {
    for (int trial = 0; trial < kTrials; ++trial) {
      StoredTrial t = make_trial(experiment, point, trial);
      t.result.skid = point == kPoints - 1 || unit(random) < 0.25;
      t.result.fell = t.result.skid && unit(random) < 0.4;
      if (t.result.skid) t.result.skid_time = 0.02 * std::ceil(1 + 2999 * unit(random));
      t.result.rms_cog_lean = 0.03 + 1e-3 * unit(random);
      t.result.max_curvature = 0.1 + 0.1 * unit(random);
      t.result.max_steer_rate = 1.0 + unit(random);
      t.run_seconds = 0.001 * (1 + trial % 7);
      rows.push_back(t);
    }
  }
  return rows;
}

// The same trials as blocks, summarised in runs of `job` trials (a job's), as a worker does.
std::vector<StoredTrialBlock> as_blocks(const std::vector<StoredTrial>& trials,
                                        std::int64_t experiment, std::size_t job) {
  std::vector<StoredTrialBlock> rows;
  for (std::size_t begin = 0; begin < trials.size();) {
    const std::int64_t point = trials[begin].point;
    std::size_t end = begin;
    while (end < trials.size() && trials[end].point == point && end - begin < job) ++end;
    std::vector<core::TrialResult> results;
    std::vector<double> seconds;
    for (std::size_t i = begin; i < end; ++i) {
      results.push_back(trials[i].result);
      seconds.push_back(trials[i].run_seconds);
    }
    for (const auto& block : core::summarize_trials(trials[begin].trial, results, seconds))
      rows.push_back({experiment, point, block, "worker-a", "0.1.0", "GNU-12 Release"});
    begin = end;
  }
  return rows;
}

void expect_close(double summary, double rows, const char* what) {
  if (std::isnan(rows)) {
    EXPECT_TRUE(std::isnan(summary)) << what;
    return;
  }
  EXPECT_NEAR(summary, rows, 1e-12 * std::abs(rows)) << what;
}

class TrialBlocks : public ::testing::Test {
 protected:
  TemporaryDirectory dir_;
  std::string path_ = (dir_.path() / "results.db").string();
};

TEST_F(TrialBlocks, AggregateAsTheSameTrialsStoredAsRows) {
  ResultStore store(path_);
  const std::int64_t rows_id = store.create_experiment(sweep("trials"), "0.1.0");
  const std::int64_t blocks_id = store.create_experiment(sweep("summary"), "0.1.0");
  const auto trials = varied_trials(rows_id);
  store.insert_trials(trials);
  const auto blocks = as_blocks(trials, blocks_id, 64);
  EXPECT_EQ(store.insert_trial_blocks(blocks), kPoints * kTrials);
  const auto by_rows = store.point_summaries(rows_id);
  const auto by_blocks = store.point_summaries(blocks_id);
  ASSERT_EQ(by_blocks.size(), by_rows.size());
  for (std::size_t p = 0; p < by_rows.size(); ++p) {
    SCOPED_TRACE("point " + std::to_string(p));
    const PointSummary &a = by_blocks[p], &b = by_rows[p];
    EXPECT_EQ(a.trials, b.trials);
    EXPECT_EQ(a.skids, b.skids);
    EXPECT_EQ(a.steady_trials, b.steady_trials);
    EXPECT_EQ(a.skid_pct, b.skid_pct);
    EXPECT_EQ(a.skid_ci_low, b.skid_ci_low);
    EXPECT_EQ(a.skid_ci_high, b.skid_ci_high);
    expect_close(a.rms_cog_lean_mean, b.rms_cog_lean_mean, "rms_cog_lean_mean");
    expect_close(a.rms_cog_lean_sd, b.rms_cog_lean_sd, "rms_cog_lean_sd");
    expect_close(a.max_curvature_mean, b.max_curvature_mean, "max_curvature_mean");
    expect_close(a.max_curvature_sd, b.max_curvature_sd, "max_curvature_sd");
    expect_close(a.max_steer_rate_mean, b.max_steer_rate_mean, "max_steer_rate_mean");
    EXPECT_EQ(a.balance_metric_trials, b.balance_metric_trials);
  }
  EXPECT_EQ(by_blocks.back().steady_trials, 0);  // every trial of the last point skids
  // Resuming cuts jobs from the same keys.
  const auto keys_rows = store.stored_trial_keys(rows_id);
  const auto keys_blocks = store.stored_trial_keys(blocks_id);
  EXPECT_EQ(keys_blocks, keys_rows);
  EXPECT_EQ(store.stored_trial_keys(blocks_id, 1, 2).size(), static_cast<std::size_t>(kTrials));
}

TEST_F(TrialBlocks, AreTheSameRowsWhateverTheJobSizeAndStoredOnce) {
  ResultStore store(path_);
  const std::int64_t id = store.create_experiment(sweep("summary"), "0.1.0");
  const auto trials = varied_trials(id);
  const auto by_64 = as_blocks(trials, id, 64);
  const auto by_128 = as_blocks(trials, id, 128);
  ASSERT_EQ(by_64.size(), by_128.size());
  for (std::size_t i = 0; i < by_64.size(); ++i) EXPECT_EQ(by_64[i].block, by_128[i].block);
  EXPECT_EQ(store.insert_trial_blocks(by_64), kPoints * kTrials);
  // The same blocks again (a job re-run after a coordinator restart): nothing new.
  EXPECT_EQ(store.insert_trial_blocks(by_128), 0);
  EXPECT_EQ(store.experiment(id)->results_done, kPoints * kTrials);
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trial_blocks"), std::to_string(by_64.size()));
  // Read back bit for bit, bitmaps with the top bit set included.
  const auto stored = store.trial_blocks(id);
  ASSERT_EQ(stored.size(), by_64.size());
  bool top_bit = false;
  for (std::size_t i = 0; i < stored.size(); ++i) {
    EXPECT_EQ(stored[i].block, by_64[i].block) << "block " << i;
    EXPECT_EQ(stored[i].worker, "worker-a");
    top_bit = top_bit || (stored[i].block.skid_bits >> 63) != 0;
  }
  EXPECT_TRUE(top_bit);
  EXPECT_EQ(store.trial_blocks(id, 1).size(), 3u);
}

TEST_F(TrialBlocks, ABlockOfAnUnknownPointIsNamedAndNothingOfTheBatchStored) {
  ResultStore store(path_);
  const std::int64_t id = store.create_experiment(sweep("summary"), "0.1.0");
  auto blocks = as_blocks(varied_trials(id), id, 64);
  blocks.back().point = kPoints;  // no such point
  try {
    store.insert_trial_blocks(blocks);
    FAIL() << "stored a block of an unknown point";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("point " + std::to_string(kPoints)), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trial_blocks"), "0");
  EXPECT_EQ(store.experiment(id)->results_done, 0);
}

TEST_F(TrialBlocks, ASummaryExperimentSaysSoInItsComputation) {
  ResultStore store(path_);
  const std::int64_t id = store.create_experiment(sweep("summary"), "0.1.0");
  const std::int64_t rows_id = store.create_experiment(sweep("trials"), "0.1.0");
  EXPECT_TRUE(spec::stores_summaries(store.experiment(id)->computation));
  EXPECT_FALSE(spec::stores_summaries(store.experiment(rows_id)->computation));
  EXPECT_EQ(spec::trials_per_point(store.experiment(id)->computation), kTrials);
}

}  // namespace
}  // namespace bikeofc::storage
