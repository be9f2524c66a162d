// The crash-loop breaker (issue 28): an adaptive experiment whose resumption ends the
// coordinator (the kernel's out-of-memory killer, imitated by BIKEOFC_TESTING_CRASH_PLANNING,
// a SIGKILL as planning starts) is resumed at most --max-resume-crashes (3) starts in a row;
// the next start marks it failed, saying why, and serves on, and `bikeofc resume` tries it
// once more, here on the service (`bikeofc resume ID --deployment NAME`).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

std::string small_threshold_spec() {
  nlohmann::json spec{{"name", "crash-loop"},
                      {"kind", "threshold"},
                      {"model", "sdp"},
                      {"duration", 5},
                      {"dt", 0.01},
                      {"seed", 5},
                      {"parameters", {{"damping", "literal"}}},
                      {"threshold",
                       {{"stimulus", "noise"},
                        {"range", {0.005, 0.5}},
                        {"scale", "log"},
                        {"levels", 11},
                        {"target", 0.5},
                        {"trial_budget", 8},
                        {"round_size", 4}}}};
  return spec.dump(2);
}

TEST(RunnerIntegrity, AnExperimentWhoseResumptionEndsTheCoordinatorIsFailedAfterThreeTimes) {
  RunnerHarness harness;
  const std::string database = harness.file("crash.db").string();
  const std::string domain = std::to_string(harness.domain());
  const std::vector<std::string> crashing{"BIKEOFC_TESTING_CRASH_PLANNING=1"};
  // Accepted, then the first planning takes the coordinator down (the submit may or may not
  // hear its reply first).
  auto* coordinator = &harness.start_coordinator(database, "coordinator-0.log", crashing);
  harness.run_cli({"submit", harness.write_file("spec.json", small_threshold_spec()), "--domain",
                   domain, "--timeout", "20"});
  ASSERT_EQ(coordinator->wait_for(seconds(60)), 128 + SIGKILL)
      << harness.read_log("coordinator-0.log");
  ASSERT_TRUE(read_experiment(database, 1).has_value());
  // Each start resumes it and dies again.
  for (int start = 1; start <= 3; ++start) {
    const std::string log = "coordinator-" + std::to_string(start) + ".log";
    coordinator = &harness.start_coordinator(database, log, crashing);
    ASSERT_EQ(coordinator->wait_for(seconds(60)), 128 + SIGKILL) << harness.read_log(log);
    EXPECT_NE(harness.read_log(log).find("resuming experiment 1"), std::string::npos);
  }
  // The fourth start breaks the loop: the experiment failed, saying why; the coordinator
  // serves on.
  coordinator = &harness.start_coordinator(database, "coordinator-4.log", crashing);
  ASSERT_TRUE(wait_until([&] { return has_status(database, 1, "failed"); }, seconds(30)))
      << harness.read_log("coordinator-4.log");
  const auto row = read_experiment(database, 1);
  EXPECT_NE(row->status_message.find("resuming it ended the coordinator 3 times in a row"),
            std::string::npos)
      << row->status_message;
  const CommandResult status = harness.run_cli({"status", "1", "--domain", domain});
  EXPECT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("ended the coordinator 3 times"), std::string::npos)
      << status.output;
  EXPECT_TRUE(coordinator->running());
  coordinator->stop();

  // Without the fault, `bikeofc resume` tries it once more, and it runs to its end.
  harness.start_coordinator(database, "coordinator-5.log");
  harness.start_worker(2, "worker.log");
  const CommandResult resumed =
      harness.run_cli({"resume", "1", "--deployment", "default"}, {"BIKEOFC_DOMAIN=" + domain});
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resumed experiment 1 on deployment default"), std::string::npos)
      << resumed.output;
  ASSERT_TRUE(wait_until([&] { return has_status(database, 1, "done"); }, seconds(90)))
      << harness.read_log("coordinator-5.log");
}

}  // namespace
}  // namespace bikeofc::testing
