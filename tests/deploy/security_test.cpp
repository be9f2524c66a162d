// Who may join (issue 6): a deployment with DDS Security on (deploy/make-security,
// deploy/cyclonedds-security.xml) runs a sweep on its certified worker, while a worker with
// a certificate from another CA and a worker with none run alongside the whole time, on
// another host of the network lab. Those two get no jobs, and participants like them read
// nothing of the deployment's traffic. Skipped where network namespaces cannot be created.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "deployment_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

class SecurityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      harness_ = std::make_unique<DeploymentHarness>();
    } catch (const NetworkLabUnavailable& why) {
      GTEST_SKIP() << "security test skipped: " << why.what();
    }
  }

  /// deploy/make-security DIR ARGUMENTS...
  void make_security(const std::string& dir, const std::vector<std::string>& arguments) const {
    std::vector<std::string> argv{BIKEOFC_TEST_DEPLOY_DIR "/make-security", dir};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    const CapturedCommand made = capture_command(argv);
    ASSERT_EQ(made.exit_code, 0) << made.output;
  }

  /// The eavesdropper's report (its JSON line; Cyclone's own messages share the log), after
  /// SIGTERM.
  static nlohmann::json report(DeploymentHarness& h, protocol::ChildProcess& eavesdropper,
                               const std::string& log) {
    eavesdropper.stop(std::chrono::seconds(10));
    const std::string text = h.read_log(log);
    std::istringstream lines(text);
    nlohmann::json found;
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty() && line.front() == '{') found = nlohmann::json::parse(line, nullptr, false);
    }
    if (!found.is_object()) ADD_FAILURE() << log << " has no report: " << text;
    return found.is_object() ? found : nlohmann::json{};
  }

  /// True when `report` shows no sample of any topic (or no participant at all).
  static bool read_nothing(const nlohmann::json& report) {
    if (report.contains("participant")) return true;
    for (const auto& [topic, count] : report.items()) {
      if (count.is_number() && count.get<std::int64_t>() != 0) return false;
    }
    return !report.empty();
  }

  std::unique_ptr<DeploymentHarness> harness_;
};

TEST_F(SecurityTest, OnlyHostsCertifiedByTheDeploymentsCaGetJobsOrSeeResults) {
  DeploymentHarness& h = *harness_;
  const NetworkLab& lab = h.lab();
  const std::string domain = std::to_string(h.domain());
  const std::string ours = h.file("security").string();
  const std::string theirs = h.file("intruder").string();
  make_security(ours, {"ca", h.deployment(), domain});
  make_security(ours, {"host", "coordinator", "coordinator"});
  make_security(ours, {"host", "worker-a", "worker"});
  // Another CA issuing a certificate with the very names a genuine one would have.
  make_security(theirs, {"ca", h.deployment(), domain});
  make_security(theirs, {"host", "worker-b", "worker"});
  const auto bundle = [](const std::string& dir, const std::string& host) {
    return std::vector<std::string>{"BIKEOFC_SECURITY_DIR=" + dir + "/hosts/" + host};
  };
  const auto coordinator_bundle = bundle(ours, "coordinator");

  h.start_coordinator(coordinator_bundle);
  protocol::ChildProcess& certified =
      h.start_worker(lab.worker_host_a(), 2, "worker-certified.log", bundle(ours, "worker-a"));
  protocol::ChildProcess& forged =
      h.start_worker(lab.worker_host_b(), 1, "worker-other-ca.log", bundle(theirs, "worker-b"));
  protocol::ChildProcess& uncertified =
      h.start_worker(lab.worker_host_b(), 1, "worker-no-certificate.log");
  const std::vector<std::string> eavesdrop{"exec", BIKEOFC_TEST_EAVESDROPPER, "--domain", domain};
  // The eavesdroppers sit on host a, beside the certified worker and away from the two
  // outsider workers on host b (which, being alike, might find each other).
  auto& no_certificate_tap = h.launch(lab.worker_host_a(), eavesdrop, "tap-no-certificate.log");
  auto& other_ca_tap =
      h.launch(lab.worker_host_a(), eavesdrop, "tap-other-ca.log", bundle(theirs, "worker-b"));
  // The control: with the coordinator's certificate the same program does read results,
  // so the zeros above come from DDS Security and not from a broken eavesdropper.
  auto& control_tap =
      h.launch(lab.coordinator_host(), eavesdrop, "tap-control.log", coordinator_bundle);
  for (const std::string log : {"tap-no-certificate.log", "tap-other-ca.log", "tap-control.log"}) {
    ASSERT_TRUE(wait_until(
        [&] {
          const std::string text = h.read_log(log);
          return text.find("listening\n") != std::string::npos ||
                 text.find("{\"error\"") != std::string::npos;
        },
        seconds(20)))
        << log << ": " << h.read_log(log);
  }

  ASSERT_TRUE(h.wait_until_joined({&certified})) << h.read_log("coordinator.log");
  // Results are volatile: the control must have matched the worker's result writer (after
  // the secure handshake) before the sweep starts, or it legitimately reads none.
  ASSERT_TRUE(wait_until(
      [&] {
        return h.read_log("tap-control.log").find("job_result writers matched: 1") !=
               std::string::npos;
      },
      seconds(20)))
      << h.read_log("tap-control.log");

  const std::string spec = h.write_file("spec.json", sdp_sweep_spec("certified-only", 100, 3, 5));
  const CommandResult submit =
      h.run_cli(lab.coordinator_host(), {"submit", spec}, coordinator_bundle);
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const std::int64_t id = submitted_id(submit.output);
  ASSERT_EQ(id, 1) << submit.output;
  ASSERT_TRUE(
      wait_until([&] { return experiment_has_status(h.database(), id, "done"); }, seconds(60)));

  // The certified worker ran every trial, with the results a loopback run gives.
  const auto rows = trial_rows(h.database(), id);
  ASSERT_EQ(rows.size(), 300u);
  EXPECT_TRUE(rows == h.loopback_reference_rows(spec, "loopback.db"));
  storage::ResultStore store(h.database());
  for (const auto& trial : store.trials(id)) ASSERT_EQ(trial.worker, worker_name(certified));

  // The other two never got a job, nor did the coordinator ever see them.
  forged.stop();
  uncertified.stop();
  for (const std::string log : {"worker-other-ca.log", "worker-no-certificate.log"}) {
    EXPECT_NE(h.read_log(log).find("executed 0 trials in 0 jobs"), std::string::npos)
        << log << ": " << h.read_log(log);
  }
  const std::string coordinator_log = h.read_log("coordinator.log");
  EXPECT_EQ(coordinator_log.find("worker " + worker_name(forged)), std::string::npos)
      << coordinator_log;
  EXPECT_EQ(coordinator_log.find("worker " + worker_name(uncertified)), std::string::npos)
      << coordinator_log;

  // Neither kind of outsider read a single sample or matched a single writer; the
  // certified control read results.
  const auto without_certificate = report(h, no_certificate_tap, "tap-no-certificate.log");
  const auto with_other_ca = report(h, other_ca_tap, "tap-other-ca.log");
  const auto control = report(h, control_tap, "tap-control.log");
  std::cout << "no certificate: " << without_certificate << "\nother CA: " << with_other_ca
            << "\ncontrol (coordinator's certificate): " << control << "\n";
  EXPECT_TRUE(read_nothing(without_certificate)) << without_certificate;
  EXPECT_TRUE(read_nothing(with_other_ca)) << with_other_ca;
  ASSERT_TRUE(control.contains("job_result")) << control;
  EXPECT_GT(control["job_result"].get<std::int64_t>(), 0) << control;

  // Nor can they ask the coordinator anything, and a worker's certificate may not either
  // (its permissions cover the worker's topics only).
  const CommandResult outsider = h.run_cli(lab.worker_host_b(), {"status", "--timeout", "3"});
  EXPECT_NE(outsider.exit_code, 0) << outsider.output;
  EXPECT_NE(outsider.output.find("no coordinator found"), std::string::npos) << outsider.output;
  const CommandResult as_worker =
      h.run_cli(lab.worker_host_a(), {"status", "--timeout", "3"}, bundle(ours, "worker-a"));
  EXPECT_NE(as_worker.exit_code, 0) << as_worker.output;
  EXPECT_NE(as_worker.output.find("Not Allowed By Security"), std::string::npos)
      << as_worker.output;
  const CommandResult operator_status =
      h.run_cli(lab.coordinator_host(), {"status", "1", "--format", "json"}, coordinator_bundle);
  EXPECT_EQ(operator_status.exit_code, 0) << operator_status.output;
}

}  // namespace
}  // namespace bikeofc::testing
