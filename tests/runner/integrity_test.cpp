// Acceptance tests of the runner's integrity (issue 10) with the real binaries: hung
// worker threads, a storm of SIGKILLs, interrupting and re-running `bikeofc run`, and
// forged results from a process on the domain. Each test has its own DDS domain and
// temporary directory (runner_harness.hpp).

#include <gtest/gtest.h>
#include <sys/ptrace.h>
#include <sys/wait.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <thread>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

/// Stops every thread of `pid` whose name starts with "bikeofc-slot" (ptrace: the other
/// threads, DDS's among them, run on), for the lifetime of this object.
class FrozenSlotThreads {
 public:
  explicit FrozenSlotThreads(pid_t pid) {
    for (const auto& task :
         std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task")) {
      std::ifstream comm(task.path() / "comm");
      std::string name;
      std::getline(comm, name);
      if (!name.starts_with("bikeofc-slot")) continue;
      const pid_t tid = std::stoi(task.path().filename().string());
      if (ptrace(PTRACE_SEIZE, tid, nullptr, nullptr) != 0) continue;
      ptrace(PTRACE_INTERRUPT, tid, nullptr, nullptr);
      int status = 0;
      waitpid(tid, &status, __WALL);
      tids_.push_back(tid);
    }
  }
  ~FrozenSlotThreads() {
    for (const pid_t tid : tids_) ptrace(PTRACE_DETACH, tid, nullptr, nullptr);
  }
  std::size_t count() const { return tids_.size(); }

 private:
  std::vector<pid_t> tids_;
};

TEST(RunnerIntegrity, FrozenSlotThreadsDelayASweepByLessThan30Seconds) {
  RunnerHarness harness;
  const int total = 4 * 200;
  const std::string spec = harness.write_file("spec.json", sweep_spec("frozen", 200, 4, 10));
  const std::string database = harness.file("sweep.db").string();
  const std::vector<std::string> slow{"BIKEOFC_TESTING_TRIAL_SLEEP_US=5000"};
  harness.start_coordinator(database, "coordinator.log");
  protocol::ChildProcess& victim = harness.start_worker(2, "worker-victim.log", slow);
  harness.start_worker(2, "worker-healthy.log", slow);
  const auto start = Clock::now();
  ASSERT_EQ(
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())}).exit_code, 0);
  ASSERT_TRUE(wait_until([&] { return stored_trials(database, 1) >= total / 8; }, seconds(60)));
  std::optional<FrozenSlotThreads> frozen;
  frozen.emplace(victim.pid());
  ASSERT_EQ(frozen->count(), 2u) << "the victim's two slot threads";
  const auto frozen_at = Clock::now();
  ASSERT_TRUE(wait_until([&] { return has_status(database, 1, "done"); }, seconds(120)))
      << harness.read_log("coordinator.log");
  const auto finished = Clock::now();
  frozen.reset();

  // The undisturbed time of the same sweep on the healthy worker's two slots.
  const double healthy_rate =
      static_cast<double>(total) / std::chrono::duration<double>(frozen_at - start).count() / 2;
  const double expected_rest = static_cast<double>(total - total / 8) / (2 * healthy_rate);
  const double took = std::chrono::duration<double>(finished - frozen_at).count();
  std::cout << "after the freeze: " << took << " s (about " << expected_rest << " s undisturbed)\n";
  EXPECT_LT(took - expected_rest, 30.0);
  const auto rows = trial_rows(database, 1);
  EXPECT_EQ(rows.size(), static_cast<std::size_t>(total));
  EXPECT_EQ(read_experiment(database, 1)->results_done, total);
  const std::string log = harness.read_log("coordinator.log");
  EXPECT_NE(log.find("past its deadline"), std::string::npos);
  EXPECT_NE(log.find("quarantined"), std::string::npos);
  EXPECT_TRUE(rows == reference_rows(harness, spec, "reference.db"));
}

TEST(RunnerIntegrity, WorkersCommandShowsSlotsJobsAndState) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", sweep_spec("workers", 200, 2, 10));
  const std::string database = harness.file("sweep.db").string();
  harness.start_coordinator(database, "coordinator.log");
  harness.start_worker(3, "worker.log", {"BIKEOFC_TESTING_TRIAL_SLEEP_US=5000"});
  ASSERT_EQ(
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())}).exit_code, 0);
  ASSERT_TRUE(wait_until([&] { return stored_trials(database, 1) > 0; }, seconds(30)));
  const CommandResult json = harness.run_cli(
      {"workers", "--format", "json", "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto document = nlohmann::json::parse(json.output);  // one array, one worker
  ASSERT_EQ(document.size(), 1u) << json.output;
  const auto& worker = document.at(0);
  EXPECT_EQ(worker.at("slots"), 3);
  EXPECT_EQ(worker.at("state"), "active");
  EXPECT_FALSE(worker.at("host").get<std::string>().empty());
  EXPECT_GE(worker.at("current").size(), 1u);
  const CommandResult table =
      harness.run_cli({"workers", "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(table.exit_code, 0) << table.output;
  EXPECT_NE(table.output.find("SLOTS"), std::string::npos);
  EXPECT_NE(table.output.find("active"), std::string::npos);
}

TEST(RunnerIntegrity, AStormOfKillsLosesAndDuplicatesNothing) {
  RunnerHarness harness;
  const int total = 4 * 1500;
  const std::string spec = harness.write_file("spec.json", sweep_spec("storm", 1500, 4, 20));
  const std::string database = harness.file("sweep.db").string();
  storm_of_kills(harness, spec, database, total, {"BIKEOFC_TESTING_TRIAL_SLEEP_US=4000"}, 12345);
  if (HasFatalFailure()) return;
  ASSERT_TRUE(wait_until([&] { return has_status(database, 1, "done"); }, seconds(120)));
  const auto rows = trial_rows(database, 1);
  EXPECT_EQ(rows.size(),
            static_cast<std::size_t>(total));  // the primary key: each trial at most once
  EXPECT_EQ(read_experiment(database, 1)->results_done, total);
  EXPECT_TRUE(rows == reference_rows(harness, spec, "reference.db"));
}

TEST(RunnerIntegrity, AnInterruptedRunContinuesWhenRunAgainAndComputesNoTrialTwice) {
  RunnerHarness harness;
  const int total = 3 * 400;
  const std::string spec = harness.write_file("spec.json", sweep_spec("interrupted", 400, 3, 20));
  const std::string database = harness.file("sweep.db").string();
  const std::vector<std::string> slow{"BIKEOFC_TESTING_TRIAL_SLEEP_US=3000"};
  const std::vector<std::string> args{"run",
                                      spec,
                                      "--db",
                                      database,
                                      "--workers",
                                      "2",
                                      "--threads-per-worker",
                                      "1",
                                      "--domain",
                                      std::to_string(harness.domain()),
                                      "--quiet"};
  protocol::ChildProcess& first = harness.start_cli(args, "first.log", slow);
  ASSERT_TRUE(wait_until([&] { return stored_trials(database, 1) >= total / 3; }, seconds(60)));
  first.send_signal(SIGINT);
  const auto code = first.wait_for(seconds(30));
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 130);
  const std::int64_t before = stored_trials(database, 1);
  ASSERT_LT(before, total);

  const CommandResult second = harness.run_cli(args, slow);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("continuing experiment 1"), std::string::npos) << second.output;
  storage::ResultStore store(database, storage::OpenMode::read_only);
  EXPECT_EQ(store.experiments().size(), 1u) << "one experiment, not two copies";
  EXPECT_EQ(trial_rows(database, 1).size(), static_cast<std::size_t>(total));
  // No trial computed twice: both runs' workers together executed the sweep once, plus at
  // most the jobs in flight at the interrupt (2 slots x 20 trials).
  std::ifstream service_log(database + ".log");
  const std::string log_text((std::istreambuf_iterator<char>(service_log)),
                             std::istreambuf_iterator<char>());
  const std::int64_t executed_total = trials_executed_in_log(log_text);
  std::cout << "trials executed over both runs: " << executed_total << " of " << total << "\n";
  EXPECT_GE(executed_total, total);
  EXPECT_LE(executed_total, total + 2 * 20);

  const CommandResult again =
      harness.run_cli({"run", spec, "--db", database, "--new", "--workers", "1", "--domain",
                       std::to_string(harness.domain()), "--quiet"});
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(storage::ResultStore(database, storage::OpenMode::read_only).experiments().size(), 2u)
      << "--new: a copy";
}

}  // namespace
}  // namespace bikeofc::testing

namespace bikeofc::testing {
namespace {

TEST(RunnerIntegrity, BadOptionsAndMissingDatabasesAreRefusedNamingThem) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", sweep_spec("options", 2, 1, 1));
  const std::string domain = std::to_string(harness.domain());
  const CommandResult timeout =
      harness.run_cli({"submit", spec, "--timeout", "1e308", "--domain", domain});
  EXPECT_EQ(timeout.exit_code, 2) << timeout.output;
  EXPECT_NE(timeout.output.find("--timeout"), std::string::npos) << timeout.output;
  const CommandResult empty_db =
      harness.run_cli({"run", spec, "--db", "", "--domain", domain, "--quiet"});
  EXPECT_EQ(empty_db.exit_code, 2) << empty_db.output;
  EXPECT_NE(empty_db.output.find("--db"), std::string::npos) << empty_db.output;
  EXPECT_FALSE(std::filesystem::exists(harness.file(".log")));
  const std::string missing = harness.file("missing.db").string();
  for (const std::vector<std::string>& command : std::vector<std::vector<std::string>>{
           {"status", "--db", missing},
           {"results", "1", "--db", missing},
           {"experiments", "--db", missing},
           {"resume", "1", "--db", missing, "--domain", domain}}) {
    const CommandResult result = harness.run_cli(command);
    EXPECT_NE(result.exit_code, 0) << command[0] << ": " << result.output;
    EXPECT_NE(result.output.find("missing.db"), std::string::npos)
        << command[0] << ": " << result.output;
    EXPECT_FALSE(std::filesystem::exists(missing)) << command[0] << " created the database";
  }
}

}  // namespace
}  // namespace bikeofc::testing

namespace bikeofc::testing {
namespace {

TEST(RunnerIntegrity, ASecondCoordinatorOnTheSameDatabaseFileIsRefusedNamingTheFirst) {
  RunnerHarness harness;
  const std::string database = harness.file("shared.db").string();
  protocol::ChildProcess& first = harness.start_coordinator(database, "first.log");
  ASSERT_TRUE(wait_until(
      [&] { return harness.read_log("first.log").find("starting") != std::string::npos; },
      std::chrono::seconds(30)));
  // Another deployment (domain), the same file: only the database lock can stop it.
  protocol::ChildProcess& second =
      harness.start_child({BIKEOFC_TEST_COORDINATOR, "--db", database, "--domain",
                           std::to_string(harness.other_domain())},
                          "second.log");
  const auto code = second.wait_for(std::chrono::seconds(30));
  ASSERT_TRUE(code.has_value()) << "the second coordinator kept running";
  EXPECT_EQ(*code, 1);
  const std::string log = harness.read_log("second.log");
  EXPECT_NE(log.find("pid " + std::to_string(first.pid())), std::string::npos) << log;
  EXPECT_TRUE(first.running());
}

}  // namespace
}  // namespace bikeofc::testing
