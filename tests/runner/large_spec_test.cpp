// A legal spec of a million points: the coordinator keeps answering status within a
// second while it accepts it, and its memory stays under the stated bound (README:
// "Limits"), inside a real memory cgroup of the units' MemoryMax=2G where one can be made
// (memory_cgroup.hpp; without root it runs outside one). A spec over the limits is refused
// with exit 2 naming the limit.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment.hpp"
#include "memory_cgroup.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double coordinator_memory_bound_megabytes = 256;

TEST(RunnerIntegrity, AMillionPointSpecNeverStallsStatus) {
  RunnerHarness harness;
  nlohmann::json spec{{"name", "million"},
                      {"model", "sdp"},
                      {"trials", 10},
                      {"duration", 5},
                      {"dt", 0.01},
                      {"seed", 1},
                      {"parameters", {{"noise", 0.015}}},
                      {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, 1000000}}}}}}};
  const std::string spec_path = harness.write_file("spec.json", spec.dump());
  const std::string database = harness.file("million.db").string();
  MemoryCgroup cgroup(std::int64_t{2} << 30);
  protocol::ChildProcess& coordinator =
      cgroup.available() ? start_coordinator_in(harness, cgroup, database, "coordinator.log")
                         : harness.start_coordinator(database, "coordinator.log");
  if (!cgroup.available()) std::cout << "outside a cgroup: " << cgroup.unavailable_reason() << "\n";
  setenv("CYCLONEDDS_URI", (std::string("file://") + BIKEOFC_TEST_DDS_CONFIG).c_str(), 1);
  protocol::DeploymentChoice choice;
  choice.domain = harness.domain();
  protocol::CoordinatorClient client(protocol::resolve_deployment(choice));
  ASSERT_TRUE(client.wait_for_coordinator(std::chrono::seconds(30)));
  protocol::ChildProcess& submit = harness.start_cli(
      {"submit", spec_path, "--domain", std::to_string(harness.domain()), "--timeout", "300"},
      "submit.log");
  double slowest = 0;
  int answers = 0;
  bool accepted = false;
  const auto deadline = Clock::now() + std::chrono::seconds(240);
  while (Clock::now() < deadline) {
    const auto asked = Clock::now();
    const protocol::Reply reply =
        client.call(protocol::RequestKind::status, 0, "", std::chrono::seconds(10));
    slowest = std::max(slowest, std::chrono::duration<double>(Clock::now() - asked).count());
    ++answers;
    ASSERT_EQ(reply.status, protocol::ReplyStatus::ok);
    const auto experiments = nlohmann::json::parse(reply.text).at("experiments");
    if (!experiments.empty() && experiments[0].at("status") == "queued" && !submit.running()) {
      accepted = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(accepted) << harness.read_log("coordinator.log") << harness.read_log("submit.log");
  EXPECT_EQ(submit.wait_for(std::chrono::seconds(1)), 0) << harness.read_log("submit.log");
  const double memory = peak_rss_megabytes(coordinator.pid());
  std::cout << answers << " status answers, slowest " << slowest << " s; coordinator peak RSS "
            << memory << " MB\n";
  EXPECT_LT(slowest, 1.0);
  EXPECT_LT(memory, coordinator_memory_bound_megabytes);
  if (cgroup.available()) {
    EXPECT_EQ(cgroup.oom_kills(), 0);
    EXPECT_TRUE(coordinator.running());
    if (const auto peak = cgroup.peak_bytes())
      std::cout << "cgroup peak (the page cache of the database included) " << (*peak >> 20)
                << " MiB of 2048\n";
  }
  const auto row = read_experiment(database, 1);
  ASSERT_TRUE(row);
  EXPECT_EQ(row->results_total, 10'000'000);
}

TEST(RunnerIntegrity, ASpecOverTheLimitsExitsTwoNamingTheLimit) {
  RunnerHarness harness;
  nlohmann::json spec{{"name", "too-big"},
                      {"model", "sdp"},
                      {"trials", 100},
                      {"duration", 5},
                      {"dt", 0.01},
                      {"seed", 1},
                      {"parameters", {{"noise", 0.015}}},
                      {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, 1000000}}}}}}};
  const std::string spec_path = harness.write_file("spec.json", spec.dump());
  const CommandResult run =
      harness.run_cli({"run", spec_path, "--db", harness.file("x.db").string(), "--domain",
                       std::to_string(harness.domain()), "--quiet"});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("limit"), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(harness.file("x.db")));
}

}  // namespace
}  // namespace bikeofc::testing
