// A control plane that stays correct without DDS Security (issue 28): a hostile participant
// on an insecure deployment (dds_hostile, one attack per message kind a worker or the
// coordinator takes; forged results are forged_results_test.cpp's) leaves every honest
// worker working. The coordinator judges every WorkerStatus by its sender first
// (coordinator/worker_roster.hpp), caps worker ids per participant and slots per worker,
// refuses a worker whose job writer it cannot create, and workers re-announce themselves
// (a heartbeat) so that a refused or lost worker record heals.

#include <gtest/gtest.h>
#include <unistd.h>

#include <set>
#include <sstream>
#include <thread>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

std::string name_of(const protocol::ChildProcess& worker) {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return std::string(host) + ":" + std::to_string(worker.pid());
}

/// The worker names of the experiment's stored trials.
std::set<std::string> trial_workers(const std::string& database, std::int64_t id) {
  std::set<std::string> names;
  storage::ResultStore store(database, storage::OpenMode::read_only);
  for (const auto& trial : store.trials(id)) names.insert(trial.worker);
  return names;
}

std::int64_t count_of(const std::string& text, const std::string& needle) {
  std::int64_t count = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++count;
  return count;
}

/// Lines of `text` holding both `a` and `b`.
std::int64_t lines_with(const std::string& text, const std::string& a, const std::string& b) {
  std::int64_t count = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    count += line.find(a) != std::string::npos && line.find(b) != std::string::npos ? 1 : 0;
  return count;
}

protocol::ChildProcess& start_hostile(RunnerHarness& harness, const std::string& mode,
                                      const std::string& log,
                                      const std::vector<std::string>& more = {}) {
  std::vector<std::string> argv{BIKEOFC_TEST_HOSTILE, "--domain", std::to_string(harness.domain()),
                                "--mode", mode};
  argv.insert(argv.end(), more.begin(), more.end());
  return harness.start_child(argv, log);
}

bool attacking(const RunnerHarness& harness) {
  return harness.read_log("hostile.log").find("attacking ") != std::string::npos;
}

bool joined(const RunnerHarness& harness, const protocol::ChildProcess& worker) {
  return lines_with(harness.read_log("coordinator.log"), "worker " + name_of(worker) + " (",
                    ") joined with") > 0;
}

std::int64_t submit(RunnerHarness& harness, const std::string& spec) {
  const CommandResult submitted = harness.run_cli({"submit", harness.write_file("spec.json", spec),
                                                   "--domain", std::to_string(harness.domain())});
  EXPECT_EQ(submitted.exit_code, 0) << submitted.output;
  return 1;
}

TEST(HostileParticipant, AForgedStoppingDisposalOrRejectionLeavesTheWorkerWorking) {
  RunnerHarness harness;
  const std::string database = harness.file("sweep.db").string();
  harness.start_coordinator(database, "coordinator.log");
  auto& worker = harness.start_worker(2, "worker.log");
  ASSERT_TRUE(wait_until([&] { return joined(harness, worker); }, seconds(30)))
      << harness.read_log("coordinator.log");
  auto& hostile = start_hostile(harness, "evict", "hostile.log", {"--seconds", "8"});
  ASSERT_TRUE(wait_until([&] { return attacking(harness); }, seconds(20)))
      << harness.read_log("hostile.log");
  // Evicted before the sweep, the idle worker would never have come back.
  std::this_thread::sleep_for(seconds(1));
  const std::int64_t id = submit(harness, sweep_spec("evict", 20, 4, 5));
  ASSERT_TRUE(wait_until([&] { return has_status(database, id, "done"); }, seconds(60)))
      << harness.read_log("coordinator.log");
  EXPECT_EQ(stored_trials(database, id), 80);
  EXPECT_EQ(trial_workers(database, id), std::set<std::string>{name_of(worker)});
  ASSERT_TRUE(hostile.wait_for(seconds(30)).has_value());
  const std::string hostile_log = harness.read_log("hostile.log");
  EXPECT_NE(hostile_log.find("\"workers_seen\":1"), std::string::npos) << hostile_log;
  const std::string log = harness.read_log("coordinator.log");
  EXPECT_NE(log.find("refused (worker status from another participant"), std::string::npos);
  EXPECT_EQ(log.find("is stopping"), std::string::npos) << log;
  EXPECT_EQ(log.find("is gone"), std::string::npos) << log;
  // The worker logged the forged rejections and worked on regardless.
  EXPECT_NE(harness.read_log("worker.log").find("forged rejection"), std::string::npos);
}

TEST(HostileParticipant, AFloodOfInventedWorkerIdsLeavesEveryHonestWorkerWorking) {
  RunnerHarness harness;
  const std::string database = harness.file("sweep.db").string();
  // Short deadlines: the one invented id the cap lets in withholds its jobs until then (before
  // the cap, each of the 300 did in turn).
  harness.start_child({BIKEOFC_TEST_COORDINATOR, "--db", database, "--domain",
                       std::to_string(harness.domain()), "--deadline-floor", "2"},
                      "coordinator.log");
  auto& first = harness.start_worker(1, "worker-1.log");
  ASSERT_TRUE(wait_until([&] { return joined(harness, first); }, seconds(30)))
      << harness.read_log("coordinator.log");
  start_hostile(harness, "flood", "hostile.log", {"--seconds", "60", "--count", "300"});
  ASSERT_TRUE(wait_until([&] { return attacking(harness); }, seconds(20)))
      << harness.read_log("hostile.log");
  std::this_thread::sleep_for(seconds(1));
  // A worker joining after the flood is admitted and gets work.
  auto& second = harness.start_worker(1, "worker-2.log");
  ASSERT_TRUE(wait_until([&] { return joined(harness, second); }, seconds(30)))
      << harness.read_log("coordinator.log");
  const std::int64_t id = submit(harness, sweep_spec("flood", 20, 4, 2));
  ASSERT_TRUE(wait_until([&] { return has_status(database, id, "done"); }, seconds(90)))
      << harness.read_log("coordinator.log");
  EXPECT_EQ(stored_trials(database, id), 80);
  EXPECT_EQ(trial_workers(database, id), (std::set<std::string>{name_of(first), name_of(second)}));
  const std::string log = harness.read_log("coordinator.log");
  EXPECT_GE(count_of(log, "refused (worker ids over the participant's cap"), 10) << log;
  EXPECT_EQ(lines_with(log, "worker hostile:", ") joined with"), 1) << "one id per participant";
  EXPECT_NE(log.find("(of 4096 announced)"), std::string::npos) << log;
  EXPECT_NE(log.find("worker hostile:0 quarantined"), std::string::npos)
      << "the one admitted id withheld its jobs until their deadlines";
  EXPECT_NE(log.find("refused (worker status from another participant"), std::string::npos)
      << "the honest ids the hostile claimed";
}

TEST(HostileParticipant, AWorkerWhoseJobWriterCannotBeMadeIsRefusedAndAdmittedOnItsHeartbeat) {
  RunnerHarness harness;
  const std::string database = harness.file("sweep.db").string();
  harness.start_coordinator(database, "coordinator.log", {"BIKEOFC_TESTING_FAIL_JOB_WRITERS=1"});
  auto& worker = harness.start_worker(1, "worker.log");
  ASSERT_TRUE(wait_until(
      [&] {
        return harness.read_log("coordinator.log").find("cannot create its job writer") !=
               std::string::npos;
      },
      seconds(30)))
      << harness.read_log("coordinator.log");
  // Its next heartbeat (within 3 s) admits it.
  ASSERT_TRUE(wait_until([&] { return joined(harness, worker); }, seconds(15)))
      << harness.read_log("coordinator.log");
  const std::int64_t id = submit(harness, sweep_spec("heal", 10, 2, 5));
  ASSERT_TRUE(wait_until([&] { return has_status(database, id, "done"); }, seconds(60)))
      << harness.read_log("coordinator.log");
  EXPECT_EQ(stored_trials(database, id), 20);
}

}  // namespace
}  // namespace bikeofc::testing
