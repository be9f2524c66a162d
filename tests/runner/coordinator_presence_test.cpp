// One coordinator per deployment (issue 10, protocol/coordinator_presence.hpp): a second
// coordinator of a running deployment refuses to start, naming the first one's host and
// pid; of two started together exactly one serves; coordinators of other deployments on
// the same domain are not in each other's way; a client that hears two coordinators
// refuses to act, naming both; a client that is told no deployment says how to name one.

#include <gtest/gtest.h>

#include "bikeofc/protocol/process_identity.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

class CoordinatorPresenceTest : public ::testing::Test {
 protected:
  protocol::ChildProcess& start(const std::string& deployment, const std::string& name,
                                const std::vector<std::string>& extra_env = {}) {
    const std::string log = name + ".log";
    logs_.push_back(log);
    return children_.emplace_back(
        std::vector<std::string>{BIKEOFC_TEST_COORDINATOR, "--db",
                                 harness_.file(name + ".db").string(), "--deployment", deployment,
                                 "--domain", std::to_string(harness_.domain())},
        harness_.file(log).string(), harness_.environment(extra_env));
  }
  bool serving(const std::string& name, seconds timeout = seconds(20)) {
    return wait_until(
        [&] {
          return harness_.read_log(name + ".log").find("the only coordinator") != std::string::npos;
        },
        timeout);
  }
  void TearDown() override {
    for (auto& child : children_) child.kill_now();
    if (HasFailure()) {
      for (const auto& log : logs_)
        std::cerr << "---- " << log << ":\n" << harness_.read_log(log) << "\n";
    }
  }

  RunnerHarness harness_;
  std::list<protocol::ChildProcess> children_;
  std::vector<std::string> logs_;
};

TEST_F(CoordinatorPresenceTest,
       ASecondCoordinatorOfARunningDeploymentExitsNamingTheFirstsHostAndPid) {
  auto& first = start("lab", "first");
  ASSERT_TRUE(serving("first"));
  auto& second = start("lab", "second");
  EXPECT_EQ(second.wait_for(seconds(15)), 1);
  const std::string log = harness_.read_log("second.log");
  EXPECT_NE(log.find("another coordinator serves deployment lab"), std::string::npos) << log;
  EXPECT_NE(log.find("host " + protocol::host_name() + ", pid " + std::to_string(first.pid())),
            std::string::npos)
      << log;
  EXPECT_TRUE(first.running());
}

TEST_F(CoordinatorPresenceTest, OfTwoCoordinatorsStartedTogetherExactlyOneServes) {
  auto& one = start("lab", "one");
  auto& other = start("lab", "other");
  // Each listens twice for a second (presence_listen) before serving.
  std::this_thread::sleep_for(seconds(6));
  EXPECT_NE(one.running(), other.running()) << "both running or both gone";
}

TEST_F(CoordinatorPresenceTest, CoordinatorsOfOtherDeploymentsOnTheSameDomainAreNotInTheWay) {
  auto& ours = start("ours", "ours");
  auto& theirs = start("theirs", "theirs");
  ASSERT_TRUE(serving("ours"));
  ASSERT_TRUE(serving("theirs"));
  EXPECT_TRUE(ours.running());
  EXPECT_TRUE(theirs.running());
  const CommandResult status = harness_.run_cli(
      {"status", "--deployment", "ours", "--domain", std::to_string(harness_.domain())});
  EXPECT_EQ(status.exit_code, 0) << status.output;
}

TEST_F(CoordinatorPresenceTest, AClientThatHearsTwoCoordinatorsRefusesToActNamingBoth) {
  auto& first = start("lab", "first");
  ASSERT_TRUE(serving("first"));
  // The testing override: a second coordinator that does not refuse, as on a network that
  // was partitioned while both started.
  auto& second = start("lab", "second", {"BIKEOFC_TESTING_ALLOW_SECOND_COORDINATOR=1"});
  ASSERT_TRUE(serving("second"));
  const std::string domain = std::to_string(harness_.domain());
  const CommandResult status =
      harness_.run_cli({"status", "--deployment", "lab", "--domain", domain});
  EXPECT_EQ(status.exit_code, 1) << status.output;
  EXPECT_NE(status.output.find("2 coordinators serve deployment lab"), std::string::npos)
      << status.output;
  EXPECT_NE(status.output.find("pid " + std::to_string(first.pid())), std::string::npos)
      << status.output;
  EXPECT_NE(status.output.find("pid " + std::to_string(second.pid())), std::string::npos)
      << status.output;
  const CommandResult cancel =
      harness_.run_cli({"cancel", "1", "--deployment", "lab", "--domain", domain});
  EXPECT_EQ(cancel.exit_code, 1) << cancel.output;
  EXPECT_NE(cancel.output.find("refusing to act"), std::string::npos) << cancel.output;
}

TEST_F(CoordinatorPresenceTest, AClientToldNoDeploymentSaysHowToNameOne) {
  const std::string home = harness_.file("home").string();
  const CommandResult status =
      harness_.run_cli({"status"}, {"HOME=" + home, "XDG_CONFIG_HOME=" + home});
  EXPECT_EQ(status.exit_code, 2) << status.output;
  EXPECT_NE(status.output.find("no bikeofc deployment named"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("--deployment NAME"), std::string::npos) << status.output;
}

}  // namespace
}  // namespace bikeofc::testing
