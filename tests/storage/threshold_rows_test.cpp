// A threshold experiment in the store (schemas/results.sql, version 9): its row and points as
// any experiment's, its trials' outcomes for the coordinator's rounds, and its thresholds
// table rows written, replaced and read back whole.

#include <gtest/gtest.h>

#include "bikeofc/storage/result_store.hpp"
#include "storage_test_support.hpp"
#include "stored_thresholds.hpp"

namespace bikeofc::storage {
namespace {

spec::ExperimentSpec window_spec() { return speed_window_spec(30); }

StoredThreshold threshold_row(std::int64_t experiment, std::int64_t grid_point,
                              const std::string& edge, double estimate) {
  StoredThreshold row;
  row.experiment_id = experiment;
  row.grid_point = grid_point;
  row.edge = edge;
  row.values = {{"noise", 0.01 * static_cast<double>(grid_point + 1)}};
  row.status = "running";
  row.estimate = estimate;
  row.interval_low = estimate - 0.01;
  row.interval_high = estimate + 1.0 / 3.0;
  row.credibility = 0.95;
  row.trials = 16;
  row.skids = 5;
  row.rounds = 2;
  row.curve_threshold = estimate + 1e-17;
  row.curve_slope = 12.5;
  row.curve_lapse = 0.004;
  return row;
}

TEST(ThresholdRows, AThresholdExperimentIsStoredWithEveryPointAndItsBudget) {
  testing_support::TemporaryDirectory directory;
  ResultStore store((directory.path() / "t.db").string());
  const std::int64_t id = store.create_experiment(window_spec(), "0.1.0");
  const auto row = store.experiment(id);
  ASSERT_TRUE(row);
  EXPECT_TRUE(std::holds_alternative<spec::ThresholdComputation>(row->computation));
  EXPECT_EQ(row->results_total, 2 * 2 * 30);  // two grid points, two edges each
  EXPECT_EQ(store.point_summaries(id).size(), 2u * 11u);
}

TEST(ThresholdRows, TrialOutcomesAreTheStoredKeysAndSkidsInOrder) {
  testing_support::TemporaryDirectory directory;
  ResultStore store((directory.path() / "t.db").string());
  const std::int64_t id = store.create_experiment(window_spec(), "0.1.0");
  std::vector<StoredTrial> trials(3);
  const std::int64_t keys[3][2] = {{12, 31}, {3, 0}, {3, 1}};
  for (int i = 0; i < 3; ++i) {
    trials[i].experiment_id = id;
    trials[i].point = keys[i][0];
    trials[i].trial = keys[i][1];
    trials[i].result.skid = i != 1;
    if (trials[i].result.skid) trials[i].result.skid_time = 1.0;
  }
  ASSERT_EQ(store.insert_trials(trials), 3);
  const std::vector<TrialOutcomeKey> expected{{3, 0, false}, {3, 1, true}, {12, 31, true}};
  EXPECT_EQ(store.trial_outcomes(id), expected);
}

TEST(ThresholdRows, ThresholdsAreReplacedAndReadBackBitForBit) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "t.db").string();
  ResultStore store(path);
  const std::int64_t id = store.create_experiment(window_spec(), "0.1.0");
  std::vector<StoredThreshold> rows{threshold_row(id, 1, "upper", 1.05),
                                    threshold_row(id, 0, "upper", 1.04),
                                    threshold_row(id, 0, "lower", 0.95)};
  store.store_thresholds(rows);
  rows[2].status = "converged";
  rows[2].trials = 24;
  store.store_thresholds(std::vector<StoredThreshold>{rows[2]});
  const auto read = ResultStore(path, OpenMode::read_only).thresholds(id);
  // By grid point, lower edge first; the replaced row once, with its new values.
  const std::vector<StoredThreshold> expected{rows[2], rows[1], rows[0]};
  EXPECT_EQ(read, expected);
  EXPECT_TRUE(store.thresholds(id + 1).empty());
}

TEST(ThresholdRows, AThresholdRowNeedsAKnownEdgeAndStatus) {
  testing_support::TemporaryDirectory directory;
  ResultStore store((directory.path() / "t.db").string());
  const std::int64_t id = store.create_experiment(window_spec(), "0.1.0");
  auto bad_edge = threshold_row(id, 0, "middle", 1.0);
  EXPECT_THROW(store.store_thresholds(std::vector<StoredThreshold>{bad_edge}), std::exception);
  auto bad_status = threshold_row(id, 0, "lower", 1.0);
  bad_status.status = "done";
  EXPECT_THROW(store.store_thresholds(std::vector<StoredThreshold>{bad_status}), std::exception);
  EXPECT_TRUE(store.thresholds(id).empty());
}

}  // namespace
}  // namespace bikeofc::storage
