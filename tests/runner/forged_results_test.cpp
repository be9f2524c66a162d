// An outsider on an insecure service deployment (no DDS Security) cannot get a result
// stored: not for jobs assigned to others (even with their sniffed nonce), not for its own
// jobs with another nonce. The sweep still completes, bit-identical to an undisturbed one.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

TEST(RunnerIntegrity, ForgedResultsAreNeverStored) {
  RunnerHarness harness;
  nlohmann::json spec{{"name", "forged"},
                      {"model", "sdp"},
                      {"trials", 200},
                      {"duration", 5},
                      {"dt", 0.01},
                      {"seed", 3},
                      {"job_size", 10},
                      {"parameters", {{"noise", 0.015}}},
                      {"sweep", {{"speed_fraction", {{"linspace", {0.95, 1.05, 3}}}}}}};
  const std::string spec_path = harness.write_file("spec.json", spec.dump());
  const std::string database = harness.file("sweep.db").string();
  harness.start_coordinator(database, "coordinator.log");
  harness.start_worker(2, "worker.log", {"BIKEOFC_TESTING_TRIAL_SLEEP_US=3000"});
  auto& forger = harness.start_child(
      {BIKEOFC_TEST_FORGER, "--domain", std::to_string(harness.domain()), "--seconds", "40"},
      "forger.log");
  std::this_thread::sleep_for(
      std::chrono::seconds(1));  // the forger is matched before the first job
  ASSERT_EQ(harness.run_cli({"submit", spec_path, "--domain", std::to_string(harness.domain())})
                .exit_code,
            0);
  ASSERT_TRUE(wait_until(
      [&] {
        const auto row = read_experiment(database, 1);
        return row && row->status == storage::ExperimentStatus::done;
      },
      seconds(120)))
      << harness.read_log("coordinator.log");
  forger.wait_for(seconds(60));
  const std::string forger_log = harness.read_log("forger.log");
  std::smatch counts;
  ASSERT_TRUE(std::regex_search(forger_log, counts,
                                std::regex("impersonations ([0-9]+) wrong_nonces ([0-9]+)")))
      << forger_log;
  std::cout << forger_log;
  EXPECT_GT(std::stoll(counts[1].str()), 0) << "the forger saw assignments of the honest worker";
  EXPECT_GT(std::stoll(counts[2].str()), 0) << "the forger was given jobs of its own";

  const auto rows = trial_rows(database, 1);
  ASSERT_EQ(rows.size(), 600u);
  for (const TrialRow& row : rows)
    ASSERT_NE(row.result.rms_cog_lean, 0.001) << "a forged trial was stored";
  const std::string log = harness.read_log("coordinator.log");
  EXPECT_NE(log.find("refused (not from the worker it was assigned to"), std::string::npos);
  EXPECT_NE(log.find("refused (wrong nonce"), std::string::npos);

  const std::string reference = harness.file("reference.db").string();
  const CommandResult run =
      harness.run_cli({"run", spec_path, "--db", reference, "--workers", "2", "--domain",
                       std::to_string(harness.other_domain()), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(rows == trial_rows(reference, 1));
}

}  // namespace
}  // namespace bikeofc::testing
