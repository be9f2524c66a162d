// Fair share between experiments (issue 28), through the real coordinator and workers: a huge
// sweep submitted first does not hold back a small experiment submitted while it runs. The
// small one's jobs are queued beside the huge one's (refill_queue's equal shares) and get
// about half the slots (JobScheduler's fair share), so it is done while most of the huge
// sweep is still to run; before, it waited until every job of the huge sweep was queued.

#include <gtest/gtest.h>

#include <chrono>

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

}  // namespace
}  // namespace bikeofc::testing
