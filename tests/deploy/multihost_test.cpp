// Multi-host acceptance tests (issue 6): the coordinator on one host of a network lab
// (three network namespaces on a private subnet, network_lab.hpp), workers on the other
// two, every process started through deploy/bin/bikeofc-launch with deploy/bikeofc.env and
// deploy/cyclonedds-multihost.xml, as systemd would start them. Skipped where network
// namespaces cannot be created.

#include <gtest/gtest.h>

#include <csignal>
#include <set>
#include <thread>

#include "deployment_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

/// Each test gets its lab in SetUp, or is skipped there with the reason.
class MultiHostTest : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      harness_ = std::make_unique<DeploymentHarness>();
    } catch (const NetworkLabUnavailable& why) {
      GTEST_SKIP() << "multi-host test skipped: " << why.what();
    }
  }
  std::unique_ptr<DeploymentHarness> harness_;
};

enum class Discovery { unicast_peers, multicast };
void PrintTo(Discovery discovery, std::ostream* out) {
  *out << (discovery == Discovery::multicast ? "multicast" : "unicast peers");
}

class MultiHostSweep : public MultiHostTest, public ::testing::WithParamInterface<Discovery> {};

TEST_P(MultiHostSweep, TrialsAcrossHostsAreBitIdenticalToALoopbackRun) {
  DeploymentHarness& h = *harness_;
  const NetworkLab& lab = h.lab();
  // Multicast: no peers at all, discovery by multicast on the lab's bridge.
  const std::vector<std::string> discovery =
      GetParam() == Discovery::multicast
          ? std::vector<std::string>{"BIKEOFC_DDS_MULTICAST=true", "BIKEOFC_DDS_PEERS="}
          : std::vector<std::string>{};
  const std::string spec = h.write_file("spec.json", sdp_sweep_spec("across-hosts", 120, 3, 10));
  h.start_coordinator(discovery);
  protocol::ChildProcess& worker_a =
      h.start_worker(lab.worker_host_a(), 1, "worker-a.log", discovery);
  protocol::ChildProcess& worker_b =
      h.start_worker(lab.worker_host_b(), 1, "worker-b.log", discovery);
  // Another deployment on the same network and the same DDS domain id (a configuration
  // mistake): its discovery tag differs, so it must see none of this deployment's jobs.
  std::vector<std::string> stranger = discovery;
  stranger.push_back("BIKEOFC_DEPLOYMENT=" + h.deployment() + "-other");
  protocol::ChildProcess& other_deployment =
      h.start_worker(lab.worker_host_b(), 1, "worker-other.log", stranger);

  // Both hosts connected first, so that both get work however fast the sweep goes.
  ASSERT_TRUE(h.wait_until_joined({&worker_a, &worker_b})) << h.read_log("coordinator.log");
  // Submitted from worker host a, watched from worker host b: the command line works from
  // any host of the deployment.
  const CommandResult submit = h.run_cli(lab.worker_host_a(), {"submit", spec}, discovery);
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const std::int64_t id = submitted_id(submit.output);
  ASSERT_EQ(id, 1) << submit.output;
  ASSERT_TRUE(
      wait_until([&] { return experiment_has_status(h.database(), id, "done"); }, seconds(60)));
  const CommandResult status =
      h.run_cli(lab.worker_host_b(), {"status", "1", "--format", "json"}, discovery);
  ASSERT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("\"status\":\"done\""), std::string::npos) << status.output;

  const auto rows = trial_rows(h.database(), id);
  ASSERT_EQ(rows.size(), 360u);
  const auto reference = h.loopback_reference_rows(spec, "loopback.db");
  ASSERT_EQ(reference.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    // Every result column compared exactly (doubles with ==, bit for bit).
    ASSERT_EQ(rows[i], reference[i])
        << "first difference at point " << rows[i].point << " trial " << rows[i].trial;
  }

  // Both worker hosts took part; the other deployment's worker took nothing.
  std::set<std::string> workers;
  storage::ResultStore store(h.database());
  for (const auto& trial : store.trials(id)) workers.insert(trial.worker);
  EXPECT_EQ(workers, (std::set<std::string>{worker_name(worker_a), worker_name(worker_b)}));
  other_deployment.stop();
  EXPECT_NE(h.read_log("worker-other.log").find("executed 0 trials"), std::string::npos)
      << h.read_log("worker-other.log");
  EXPECT_EQ(h.read_log("coordinator.log").find("worker " + worker_name(other_deployment)),
            std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Discovery, MultiHostSweep,
                         ::testing::Values(Discovery::unicast_peers, Discovery::multicast),
                         [](const auto& info) {
                           return info.param == Discovery::multicast ? "Multicast" : "UnicastPeers";
                         });

enum class CutOff { link_down, processes_killed };
void PrintTo(CutOff cut, std::ostream* out) {
  *out << (cut == CutOff::link_down ? "link down" : "processes killed");
}

class MultiHostCutOff : public MultiHostTest, public ::testing::WithParamInterface<CutOff> {};

TEST_P(MultiHostCutOff, WorkerHostLostMidSweepLosesNoTrial) {
  DeploymentHarness& h = *harness_;
  const NetworkLab& lab = h.lab();
  const int total = 4 * 300;
  const std::string spec = h.write_file("spec.json", sdp_sweep_spec("cut-off", 300, 4, 20));
  h.start_coordinator();
  // 10 ms per trial: the sweep lasts several seconds, so the cut lands in its middle.
  const std::vector<std::string> slow{"BIKEOFC_TESTING_TRIAL_SLEEP_US=10000"};
  protocol::ChildProcess& worker_a = h.start_worker(lab.worker_host_a(), 2, "worker-a.log", slow);
  protocol::ChildProcess& worker_b = h.start_worker(lab.worker_host_b(), 2, "worker-b.log", slow);
  ASSERT_TRUE(h.wait_until_joined({&worker_a, &worker_b})) << h.read_log("coordinator.log");
  const CommandResult submit = h.run_cli(lab.coordinator_host(), {"submit", spec});
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const std::int64_t id = submitted_id(submit.output);
  ASSERT_EQ(id, 1) << submit.output;

  ASSERT_TRUE(
      wait_until([&] { return stored_trial_count(h.database(), id) >= total / 5; }, seconds(60)));
  const auto cut_at = std::chrono::steady_clock::now();
  if (GetParam() == CutOff::link_down) {
    lab.set_link(lab.worker_host_b(), false);
  } else {
    for (const int pid : lab.processes_on(lab.worker_host_b())) ::kill(pid, SIGKILL);
  }
  ASSERT_LT(stored_trial_count(h.database(), id), total) << "the cut landed after the sweep";
  ASSERT_TRUE(
      wait_until([&] { return h.read_log("coordinator.log").find("is gone") != std::string::npos; },
                 seconds(15)))
      << h.read_log("coordinator.log");
  const double noticed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - cut_at).count();
  std::cout << "worker host cut off ("
            << (GetParam() == CutOff::link_down ? "link down" : "processes killed")
            << "), noticed after " << noticed << " s\n";
  RecordProperty("cut_off_detection_seconds", std::to_string(noticed));
  // deploy/bikeofc.env's lease is 2 s; allow for a busy 2-core machine.
  EXPECT_LT(noticed, 5.0);
  // A network that comes back: the host rejoins; whatever it still sends for its old jobs
  // is stale and must not be stored twice.
  if (GetParam() == CutOff::link_down) lab.set_link(lab.worker_host_b(), true);

  ASSERT_TRUE(
      wait_until([&] { return experiment_has_status(h.database(), id, "done"); }, seconds(60)));
  EXPECT_NE(h.read_log("coordinator.log").find("unfinished jobs re-queued"), std::string::npos);
  if (GetParam() == CutOff::link_down) {
    EXPECT_TRUE(wait_until([&] { return h.times_joined(worker_b) >= 2; }, seconds(15)))
        << "worker host b did not rejoin";
  }
  // Each (point, trial) once (the primary key), and every one of them there.
  const auto rows = trial_rows(h.database(), id);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(total));
  EXPECT_EQ(read_experiment(h.database(), id)->results_done, total);
  EXPECT_EQ(read_experiment(h.database(), id)->results_failed, 0);
  const auto reference = h.loopback_reference_rows(spec, "loopback.db");
  EXPECT_TRUE(rows == reference);

  // Same aggregates as the undisturbed run (sums over equal values in equal order).
  storage::ResultStore disturbed(h.database()), undisturbed(h.file("loopback.db").string());
  const auto a = disturbed.point_summaries(id), b = undisturbed.point_summaries(1);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].trials, b[i].trials);
    EXPECT_EQ(a[i].skids, b[i].skids);
    EXPECT_NEAR(a[i].rms_cog_lean_mean, b[i].rms_cog_lean_mean,
                1e-12 * std::abs(b[i].rms_cog_lean_mean));
  }
}

INSTANTIATE_TEST_SUITE_P(Ways, MultiHostCutOff,
                         ::testing::Values(CutOff::link_down, CutOff::processes_killed),
                         [](const auto& info) {
                           return info.param == CutOff::link_down ? "LinkDown" : "ProcessesKilled";
                         });

}  // namespace
}  // namespace bikeofc::testing
