// Fair share between experiments (issue 28), through the real coordinator and workers: a huge
// sweep submitted first does not hold back a small experiment submitted while it runs. The
// small one's jobs are queued beside the huge one's (refill_queue's equal shares) and get
// about half the slots (JobScheduler's fair share), so it is done while most of the huge
// sweep is still to run; before, it waited until every job of the huge sweep was queued.
// And at the intake: a small submission sent while a huge sweep's points are being stored is
// accepted between two of its transactions, within seconds, not after all of them.

#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::seconds;

TEST(FairShare, ASmallExperimentSubmittedAfterAHugeSweepIsDoneWhileTheSweepStillRuns) {
  RunnerHarness harness;
  const std::string database = harness.file("fair.db").string();
  harness.start_coordinator(database, "coordinator.log");
  // 20 ms per trial on 4 slots: about 200 trials/s, the huge sweep's 4,000 trials in 20 s.
  for (int i = 0; i < 2; ++i) {
    harness.start_worker(2, "worker-" + std::to_string(i) + ".log",
                         {"BIKEOFC_TESTING_TRIAL_SLEEP_US=20000"});
  }
  const std::string domain = std::to_string(harness.domain());
  const std::string huge = harness.write_file("huge.json", sweep_spec("huge", 400, 10, 5));
  ASSERT_EQ(harness.run_cli({"submit", huge, "--domain", domain}).exit_code, 0);
  // Running on every slot, with the queue filled from it.
  ASSERT_TRUE(wait_until([&] { return stored_trials(database, 1) >= 100; }, seconds(60)))
      << harness.read_log("coordinator.log");

  const std::string small = harness.write_file("small.json", sweep_spec("small", 10, 2, 5));
  const auto submitted = Clock::now();
  ASSERT_EQ(harness.run_cli({"submit", small, "--domain", domain}).exit_code, 0);
  ASSERT_TRUE(wait_until([&] { return has_status(database, 2, "done"); }, seconds(60)))
      << harness.read_log("coordinator.log");
  const double small_seconds = std::chrono::duration<double>(Clock::now() - submitted).count();
  const std::int64_t huge_stored = stored_trials(database, 1);
  std::cout << "the small experiment (20 trials) was done " << small_seconds
            << " s after its submission, with " << huge_stored
            << " of the huge sweep's 4000 trials stored\n";
  EXPECT_EQ(stored_trials(database, 2), 20);
  // With the fair share it runs at once on about half the slots (4 jobs of 5 trials: well
  // under a second of work); first come, first served would hold it until the huge sweep's
  // last jobs were queued, some 3,600 trials in.
  EXPECT_LT(huge_stored, 2000) << harness.read_log("coordinator.log");
  EXPECT_LT(small_seconds, 8.0);

  // The huge sweep is unharmed: cancelled here to keep the test short, its rows sound.
  ASSERT_EQ(harness.run_cli({"cancel", "1", "--domain", domain}).exit_code, 0);
  EXPECT_TRUE(has_status(database, 1, "cancelled"));
  const auto rows = trial_rows(database, 1);
  EXPECT_GE(static_cast<std::int64_t>(rows.size()), huge_stored);
}

TEST(FairShare, ASmallSubmissionBehindAHugeOneIsAcceptedWithinSeconds) {
  RunnerHarness harness;
  const std::string database = harness.file("intake.db").string();
  // 40,000 points in 20 transactions, with 300 ms after each: the huge submission is
  // accepting for at least 6 s however fast this machine stores (here it stored 200,000 points
  // in 2.9 s once, before the small submission arrived), and the small one, which waits for
  // one transaction at most, is asked to be accepted within 3 s.
  harness.start_coordinator(database, "coordinator.log", {"BIKEOFC_TESTING_INTAKE_PAUSE_MS=300"});
  const std::string domain = std::to_string(harness.domain());
  nlohmann::json huge{{"name", "huge"},
                      {"model", "sdp"},
                      {"trials", 1},
                      {"duration", 1},
                      {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, 40000}}}}}}};
  auto& huge_submit = harness.start_cli({"submit", harness.write_file("huge.json", huge.dump()),
                                         "--domain", domain, "--timeout", "300"},
                                        "huge-submit.log");
  ASSERT_TRUE(wait_until(
      [&] {
        const auto row = read_experiment(database, 1);
        return row && row->status == storage::ExperimentStatus::accepting;
      },
      seconds(60)))
      << harness.read_log("coordinator.log");
  const auto submitted = Clock::now();
  const CommandResult small =
      harness.run_cli({"submit", harness.write_file("small.json", sweep_spec("small", 10, 2, 5)),
                       "--domain", domain});
  const double small_seconds = std::chrono::duration<double>(Clock::now() - submitted).count();
  ASSERT_EQ(small.exit_code, 0) << small.output;
  const auto huge_row = read_experiment(database, 1);
  ASSERT_TRUE(huge_row);
  std::cout << "the small submission was accepted in " << small_seconds << " s, the huge one still "
            << storage::to_string(huge_row->status) << "\n";
  EXPECT_EQ(huge_row->status, storage::ExperimentStatus::accepting) << "not behind all of it";
  EXPECT_LT(small_seconds, 3.0);
  EXPECT_TRUE(has_status(database, 2, "queued"));
  EXPECT_EQ(huge_submit.wait_for(seconds(120)), 0) << harness.read_log("huge-submit.log");
  EXPECT_TRUE(has_status(database, 1, "queued"));
  EXPECT_EQ(read_experiment(database, 1)->results_total, 40000);
}

}  // namespace
}  // namespace bikeofc::testing
