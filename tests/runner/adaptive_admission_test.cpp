// Admission and planning of adaptive experiments (issue 28): a threshold spec whose planning
// would exhaust the coordinator (the review's 462-byte spec, OOM-killed at 2 GB) is refused
// at submission, exit 2, naming the limit; one just under the limit is planned within
// MemoryMax=2G; and while thousands of thresholds plan (on the coordinator's planner thread)
// status answers within a second.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::seconds;

double peak_rss_megabytes(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.starts_with("VmHWM:")) return std::stod(line.substr(6)) / 1024.0;
  }
  return -1;
}

std::string threshold_spec(const std::string& name, nlohmann::json prior, int grid_points,
                           int levels, int round_size) {
  nlohmann::json spec{{"name", name},
                      {"kind", "threshold"},
                      {"model", "sdp"},
                      {"duration", 5},
                      {"dt", 0.01},
                      {"seed", 3},
                      {"threshold",
                       {{"stimulus", "noise"},
                        {"range", {0.002, 0.1}},
                        {"scale", "log"},
                        {"levels", levels},
                        {"target", 0.5},
                        {"trial_budget", 64},
                        {"round_size", round_size},
                        {"prior", std::move(prior)}}}};
  if (grid_points > 1)
    spec["sweep"] = {{"speed_fraction", {{"linspace", {0.9, 1.1, grid_points}}}}};
  return spec.dump();
}

std::int64_t stored_thresholds(const std::string& database, std::int64_t id) {
  try {
    storage::ResultStore store(database, storage::OpenMode::read_only);
    return static_cast<std::int64_t>(store.thresholds(id).size());
  } catch (const std::exception&) {
    return 0;
  }
}

TEST(AdaptiveAdmission, APriorGridThatWouldExhaustTheCoordinatorIsRefusedAtSubmission) {
  RunnerHarness harness;
  const std::string database = harness.file("oom.db").string();
  auto& coordinator = harness.start_coordinator(database, "coordinator.log");
  const std::string spec = threshold_spec(
      "oom", {{"threshold_points", 2000}, {"slope_points", 200}, {"lapse_points", 20}}, 1, 41, 32);
  const CommandResult submitted = harness.run_cli({"submit", harness.write_file("spec.json", spec),
                                                   "--domain", std::to_string(harness.domain())});
  EXPECT_EQ(submitted.exit_code, 2) << submitted.output;
  EXPECT_NE(submitted.output.find("max_planning_bytes = 1073741824"), std::string::npos)
      << submitted.output;
  EXPECT_FALSE(read_experiment(database, 1).has_value()) << "nothing stored";
  EXPECT_TRUE(coordinator.running());
  EXPECT_LT(peak_rss_megabytes(coordinator.pid()), 256);
}

TEST(AdaptiveAdmission, ASpecJustUnderThePlanningLimitIsPlannedWithinTwoGigabytes) {
  RunnerHarness harness;
  const std::string database = harness.file("under.db").string();
  auto& coordinator = harness.start_coordinator(database, "coordinator.log");
  // A model grid of 61 levels x 2000 x 100 x 3 grid points: 856 MiB estimated, under the
  // 1 GiB limit (spec/planning_cost.hpp); one trial per round keeps the placement short.
  const std::string spec = threshold_spec(
      "under", {{"threshold_points", 2000}, {"slope_points", 100}, {"lapse_points", 3}}, 1, 61, 1);
  const CommandResult submitted = harness.run_cli({"submit", harness.write_file("spec.json", spec),
                                                   "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  // Round 0 planned and its threshold stored.
  ASSERT_TRUE(wait_until([&] { return stored_thresholds(database, 1) == 1; }, seconds(120)))
      << harness.read_log("coordinator.log");
  ASSERT_TRUE(coordinator.running());
  const double peak = peak_rss_megabytes(coordinator.pid());
  std::cout << "coordinator peak RSS " << peak << " MB planning a spec estimated at 856 MiB\n";
  EXPECT_LT(peak, 2048);
  EXPECT_LT(peak, 856 + 256) << "the estimate bounds the planner's memory";
}

TEST(AdaptiveAdmission, StatusAnswersWithinASecondWhileThreeThousandThresholdsPlan) {
  RunnerHarness harness;
  const std::string database = harness.file("plan.db").string();
  harness.start_coordinator(database, "coordinator.log");
  setenv("CYCLONEDDS_URI", (std::string("file://") + BIKEOFC_TEST_DDS_CONFIG).c_str(), 1);
  protocol::DeploymentChoice choice;
  choice.domain = harness.domain();
  protocol::CoordinatorClient client(protocol::resolve_deployment(choice));
  ASSERT_TRUE(client.wait_for_coordinator(seconds(30)));
  // 3,000 thresholds of a 51 x 8 x 2 prior on 41 levels: round 0's placement is about 3e9
  // grid evaluations, seconds of the planner's thread.
  const std::string spec = threshold_spec(
      "plan", {{"threshold_points", 51}, {"slope_points", 8}, {"lapse_points", 2}}, 3000, 41, 32);
  const CommandResult submitted =
      harness.run_cli({"submit", harness.write_file("spec.json", spec), "--domain",
                       std::to_string(harness.domain()), "--timeout", "120"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  double slowest = 0;
  int answers_while_planning = 0;
  const auto deadline = Clock::now() + seconds(300);
  while (Clock::now() < deadline && stored_thresholds(database, 1) == 0) {
    // Asked while round 0 is being planned (its thresholds are stored when it is done).
    const auto asked = Clock::now();
    const protocol::Reply reply = client.call(protocol::RequestKind::status, 0, "", seconds(60));
    const double waited = std::chrono::duration<double>(Clock::now() - asked).count();
    ASSERT_EQ(reply.status, protocol::ReplyStatus::ok);
    slowest = std::max(slowest, waited);
    ++answers_while_planning;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  std::cout << answers_while_planning << " status answers while planning, slowest " << slowest
            << " s\n";
  EXPECT_GE(answers_while_planning, 3) << "the planning was too quick to show anything";
  EXPECT_LT(slowest, 1.0);
  EXPECT_EQ(stored_thresholds(database, 1), 3000) << harness.read_log("coordinator.log");
}

}  // namespace
}  // namespace bikeofc::testing
