#include "deployment_harness.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "bikeofc/protocol/process_identity.hpp"

namespace bikeofc::testing {

namespace {

// Network namespace names must be short and plain: the lab's label is the test's number.
std::string lab_label() {
  static int count = 0;
  std::string label = "t";
  label += std::to_string(++count);  // (not "t" + ...: GCC 12 warns falsely, -Wrestrict)
  return label;
}

}  // namespace

DeploymentHarness::DeploymentHarness()
    : domain_(current_test_name()),
      reference_domain_(current_test_name() + "#reference"),
      deployment_("test-" + std::to_string(getpid()) + "-" + protocol::random_hex(4)),
      lab_(std::make_unique<NetworkLab>(lab_label())) {}

DeploymentHarness::~DeploymentHarness() {
  for (auto& child : children_) child.kill_now();  // by PID, before the lab goes
  if (::testing::Test::HasFailure()) {
    std::cerr << "---- deployment " << deployment_ << ", DDS domain " << domain_.id()
              << ", directory " << dir_.path() << "\n";
    for (const std::string& log : logs_)
      std::cerr << "---- " << log << ":\n" << read_log(log) << "\n";
  }
}

std::string DeploymentHarness::write_file(const std::string& name, const std::string& text) const {
  const auto path = file(name);
  std::ofstream(path) << text;
  return path.string();
}

std::vector<std::string> DeploymentHarness::settings(const LabHost& host,
                                                     const std::vector<std::string>& extra) const {
  std::vector<std::string> env{
      "BIKEOFC_DEPLOYMENT=" + deployment_,
      "BIKEOFC_DOMAIN=" + std::to_string(domain()),
      "BIKEOFC_DDS_INTERFACE=" + host.interface,
      "BIKEOFC_DDS_PEERS=" + lab_->coordinator_host().address,
      "BIKEOFC_DATABASE=" + database(),
      "BIKEOFC_SECURITY_DIR=",
      // The lab is closed; the security test sets BIKEOFC_SECURITY_DIR where it matters.
      "BIKEOFC_INSECURE=true",
      "BIKEOFC_DEPLOY_DIR=" BIKEOFC_TEST_DEPLOY_DIR,
      "BIKEOFC_COORDINATOR=" BIKEOFC_TEST_COORDINATOR,
      "BIKEOFC_WORKER=" BIKEOFC_TEST_WORKER,
      "BIKEOFC_CLI=" BIKEOFC_TEST_CLI,
  };
  // ChildProcess appends overrides; keep only the last setting of each name.
  for (const std::string& setting : extra) {
    const std::string name = setting.substr(0, setting.find('=') + 1);
    std::erase_if(env, [&](const std::string& existing) { return existing.rfind(name, 0) == 0; });
    env.push_back(setting);
  }
  return env;
}

protocol::ChildProcess& DeploymentHarness::launch(
    const LabHost& host, const std::vector<std::string>& launcher_arguments,
    const std::string& log_name, const std::vector<std::string>& extra) {
  std::vector<std::string> argv = lab_->run_on(host);
  argv.push_back(BIKEOFC_TEST_DEPLOY_DIR "/bin/bikeofc-launch");
  argv.push_back(BIKEOFC_TEST_DEPLOY_DIR "/bikeofc.env");
  argv.insert(argv.end(), launcher_arguments.begin(), launcher_arguments.end());
  if (std::find(logs_.begin(), logs_.end(), log_name) == logs_.end()) logs_.push_back(log_name);
  // ip netns exec and bikeofc-launch both exec: the child's PID is the program's own.
  return children_.emplace_back(argv, file(log_name).string(), settings(host, extra));
}

protocol::ChildProcess& DeploymentHarness::start_coordinator(
    const std::vector<std::string>& extra) {
  return launch(lab_->coordinator_host(), {"coordinator"}, "coordinator.log", extra);
}

protocol::ChildProcess& DeploymentHarness::start_worker(const LabHost& host, int threads,
                                                        const std::string& log_name,
                                                        const std::vector<std::string>& extra) {
  std::vector<std::string> env{"BIKEOFC_WORKER_THREADS=" + std::to_string(threads)};
  env.insert(env.end(), extra.begin(), extra.end());
  return launch(host, {"worker"}, log_name, env);
}

CommandResult DeploymentHarness::run_cli(const LabHost& host,
                                         const std::vector<std::string>& arguments,
                                         const std::vector<std::string>& extra,
                                         std::chrono::seconds timeout) {
  static int counter = 0;
  const std::string log_name = "cli-" + std::to_string(++counter) + "-" + host.name + ".log";
  std::vector<std::string> launcher_arguments{"bikeofc"};
  launcher_arguments.insert(launcher_arguments.end(), arguments.begin(), arguments.end());
  protocol::ChildProcess& child = launch(host, launcher_arguments, log_name, extra);
  CommandResult result;
  const auto code = child.wait_for(timeout);
  result.exit_code = code ? *code : child.kill_now();
  result.output = read_log(log_name);
  return result;
}

std::string DeploymentHarness::read_log(const std::string& log_name) const {
  std::ifstream in(file(log_name));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t DeploymentHarness::times_joined(const protocol::ChildProcess& worker) const {
  const std::string log = read_log("coordinator.log");
  const std::string name = "worker " + worker_name(worker) + " (";
  std::size_t count = 0;
  for (auto at = log.find(name); at != std::string::npos; at = log.find(name, at + 1)) {
    const auto close = log.find(')', at);
    if (close != std::string::npos && log.compare(close + 1, 12, " joined with") == 0) ++count;
  }
  return count;
}

bool DeploymentHarness::wait_until_joined(const std::vector<const protocol::ChildProcess*>& workers,
                                          std::chrono::seconds timeout) const {
  return wait_until(
      [&] {
        return std::all_of(workers.begin(), workers.end(),
                           [&](const auto* worker) { return times_joined(*worker) > 0; });
      },
      timeout);
}

std::vector<TrialRow> DeploymentHarness::loopback_reference_rows(const std::string& spec_path,
                                                                 const std::string& db_name) {
  const std::string reference = file(db_name).string();
  const std::string log_name = db_name + ".run.log";
  logs_.push_back(log_name);
  protocol::ChildProcess& run = children_.emplace_back(
      std::vector<std::string>{BIKEOFC_TEST_CLI, "run", spec_path, "--db", reference, "--workers",
                               "2", "--domain", std::to_string(reference_domain_.id()), "--quiet"},
      file(log_name).string(),
      std::vector<std::string>{"CYCLONEDDS_URI=file://" BIKEOFC_TEST_DEPLOY_DIR
                               "/cyclonedds-loopback.xml"});
  const auto code = run.wait_for(std::chrono::seconds(120));
  EXPECT_EQ(code.value_or(-1), 0) << read_log(log_name);
  return trial_rows(reference, 1);
}

std::string sdp_sweep_spec(const std::string& name, int trials, int points, int job_size) {
  const nlohmann::json spec{{"name", name},
                            {"model", "sdp"},
                            {"trials", trials},
                            {"duration", 5},
                            {"dt", 0.01},
                            {"seed", 7},
                            {"job_size", job_size},
                            {"parameters", {{"noise", 0.015}, {"damping", "literal"}}},
                            {"sweep", {{"speed_fraction", {{"linspace", {0.95, 1.05, points}}}}}},
                            {"combine", "grid"}};
  return spec.dump(2);
}

std::int64_t submitted_id(const std::string& output) {
  static const std::regex line("(^|\n)([0-9]+)\n");
  std::smatch match;
  return std::regex_search(output, match, line) ? std::stoll(match[2].str()) : 0;
}

bool experiment_has_status(const std::string& database, std::int64_t id,
                           const std::string& status) {
  const auto row = read_experiment(database, id);
  return row && storage::to_string(row->status) == status;
}

std::int64_t stored_trial_count(const std::string& database, std::int64_t id) {
  const auto row = read_experiment(database, id);
  return row ? row->results_done : 0;
}

std::string worker_name(const protocol::ChildProcess& worker) {
  return protocol::host_name() + ":" + std::to_string(worker.pid());
}

}  // namespace bikeofc::testing
