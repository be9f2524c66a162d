// Threshold experiments on the real coordinator, workers and `bikeofc` (issue 15, step 3):
// the same spec gives the same trials and the same thresholds with 1 and 3 workers, and
// after the coordinator is killed mid-run and restarted (docs/ADAPTIVE.md). Each test on its
// own DDS domain and in its own temporary directory (runner_harness.hpp).

#include <gtest/gtest.h>

#include <csignal>
#include <nlohmann/json.hpp>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

// The SDP's noise threshold (half the trials skid) at two speeds, in 5 s trials: two
// thresholds, each of up to 6 rounds of 8.
std::string threshold_spec() {
  nlohmann::json spec{{"name", "noise-threshold"},
                      {"kind", "threshold"},
                      {"model", "sdp"},
                      {"duration", 5},
                      {"dt", 0.01},
                      {"seed", 11},
                      {"parameters", {{"damping", "literal"}}},
                      {"sweep", {{"speed_fraction", {0.95, 1.05}}}},
                      {"threshold",
                       {{"stimulus", "noise"},
                        {"range", {0.005, 0.5}},
                        {"scale", "log"},
                        {"levels", 21},
                        {"target", 0.5},
                        {"trial_budget", 48},
                        {"round_size", 8}}}};
  return spec.dump(2);
}

std::vector<storage::StoredThreshold> thresholds(const std::string& database, std::int64_t id) {
  storage::ResultStore store(database, storage::OpenMode::read_only);
  return store.thresholds(id);
}

void expect_finished_thresholds(const std::vector<storage::StoredThreshold>& rows) {
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.edge, "single");
    EXPECT_EQ(row.status, "budget_spent");
    EXPECT_EQ(row.trials, 48);
    EXPECT_EQ(row.rounds, 6);
    EXPECT_LE(row.interval_low, row.estimate);
    EXPECT_LE(row.estimate, row.interval_high);
  }
  EXPECT_NE(rows[0].values, rows[1].values);
}

TEST(ThresholdRunner, OneAndThreeWorkersGiveTheSameTrialsAndThresholds) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", threshold_spec());
  const auto one = reference_rows(harness, spec, "one.db", 1);
  const auto three = reference_rows(harness, spec, "three.db", 3);
  ASSERT_EQ(one.size(), 2u * 48u);
  EXPECT_TRUE(one == three);
  for (std::size_t i = 0; i < std::min(one.size(), three.size()); ++i) {
    ASSERT_EQ(one[i], three[i]) << "first difference at point " << one[i].point << " trial "
                                << one[i].trial;
  }
  const auto a = thresholds(harness.file("one.db").string(), 1);
  expect_finished_thresholds(a);
  EXPECT_EQ(a, thresholds(harness.file("three.db").string(), 1));
  // The rounds went where the outcomes sent them: not all on one level.
  std::set<std::int64_t> points;
  for (const auto& row : one) points.insert(row.point);
  EXPECT_GT(points.size(), 4u);
}

TEST(ThresholdRunner, KilledAndRestartedCoordinatorContinuesIdentically) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", threshold_spec());
  const std::string database = harness.file("threshold.db").string();
  protocol::ChildProcess& first = harness.start_coordinator(database, "coordinator-1.log");
  const std::vector<std::string> slow{"BIKEOFC_TESTING_TRIAL_SLEEP_US=40000"};
  harness.start_worker(1, "worker-1.log", slow);
  harness.start_worker(1, "worker-2.log", slow);
  const CommandResult submit =
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const std::int64_t id = 1;

  ASSERT_TRUE(wait_until([&] { return stored_trials(database, id) >= 28; }, seconds(60)));
  first.send_signal(SIGKILL);
  first.wait_for(seconds(5));
  const auto before = stored_row_identities(database, id);
  ASSERT_LT(before.size(), 2u * 48u) << "the kill landed after the run";

  harness.start_coordinator(database, "coordinator-2.log");
  ASSERT_TRUE(wait_until([&] { return has_status(database, id, "done"); }, seconds(120)));
  // No stored trial was run again or rewritten.
  const auto after = stored_row_identities(database, id);
  ASSERT_EQ(after.size(), 2u * 48u);
  for (const auto& row : before) {
    EXPECT_NE(std::find(after.begin(), after.end(), row), after.end())
        << "point " << row.point << " trial " << row.trial << " was rewritten";
  }
  const auto rows = trial_rows(database, id);
  const auto reference = reference_rows(harness, spec, "reference.db", 1);
  EXPECT_TRUE(rows == reference);
  const auto disturbed = thresholds(database, id);
  expect_finished_thresholds(disturbed);
  EXPECT_EQ(disturbed, thresholds(harness.file("reference.db").string(), 1));
}

}  // namespace
}  // namespace bikeofc::testing
