// Acceptance tests of the experiment runner (issue 3): the real coordinator, workers and
// `bikeofc` processes on loopback DDS, each test on its own DDS domain and in its own
// temporary directory (runner_harness.hpp). Sweeps are small SDP sweeps of 5 s trials;
// the kill tests slow the workers down with BIKEOFC_TESTING_TRIAL_SLEEP_US so that the
// kill lands in the middle of the sweep.

#include <gtest/gtest.h>

#include <csignal>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <thread>

#include "bikeofc/protocol/process_identity.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

std::int64_t first_id(const std::string& output) {
  static const std::regex line("(^|\n)([0-9]+)\n");
  std::smatch match;
  if (!std::regex_search(output, match, line)) return 0;
  return std::stoll(match[2].str());
}

TEST(Runner, OneAndThreeWorkersGiveBitIdenticalTrials) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", sweep_spec("identical", 40, 3, 8));
  const auto one = reference_rows(harness, spec, "one.db", 1);
  const auto three = reference_rows(harness, spec, "three.db", 3);
  ASSERT_EQ(one.size(), 120u);
  // Exact comparison of every result column (doubles compared with ==, bit for bit).
  EXPECT_TRUE(one == three);
  for (std::size_t i = 0; i < std::min(one.size(), three.size()); ++i) {
    ASSERT_EQ(one[i], three[i]) << "first difference at point " << one[i].point << " trial "
                                << one[i].trial;
  }
}

TEST(Runner, KilledWorkerLosesNoTrial) {
  RunnerHarness harness;
  const int total = 4 * 500;
  const std::string spec = harness.write_file("spec.json", sweep_spec("kill-worker", 500, 4, 25));
  const std::string database = harness.file("sweep.db").string();
  harness.start_coordinator(database, "coordinator.log");
  const std::vector<std::string> slow{"BIKEOFC_TESTING_TRIAL_SLEEP_US=4000"};
  protocol::ChildProcess& victim = harness.start_worker(1, "worker-victim.log", slow);
  harness.start_worker(1, "worker-2.log", slow);
  harness.start_worker(1, "worker-3.log", slow);
  const CommandResult submit =
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const std::int64_t id = first_id(submit.output);
  ASSERT_EQ(id, 1);

  ASSERT_TRUE(wait_until([&] { return stored_trials(database, id) >= total / 5; }, seconds(60)));
  const auto killed_at = std::chrono::steady_clock::now();
  victim.send_signal(SIGKILL);
  victim.wait_for(seconds(5));
  ASSERT_LT(stored_trials(database, id), total) << "the kill landed after the sweep";
  ASSERT_TRUE(wait_until(
      [&] { return harness.read_log("coordinator.log").find("is gone") != std::string::npos; },
      seconds(10)));
  const double detection =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  std::cout << "killed worker noticed after " << detection << " s\n";
  RecordProperty("worker_death_detection_seconds", std::to_string(detection));
  EXPECT_LT(detection, 3.0);

  ASSERT_TRUE(wait_until([&] { return has_status(database, id, "done"); }, seconds(90)));
  const auto rows = trial_rows(database, id);
  EXPECT_EQ(rows.size(), static_cast<std::size_t>(total));  // primary key: each (point, trial) once
  EXPECT_EQ(read_experiment(database, id)->results_done, total);
  EXPECT_NE(harness.read_log("coordinator.log").find("unfinished jobs re-queued"),
            std::string::npos);

  const auto reference = reference_rows(harness, spec, "reference.db");
  EXPECT_TRUE(rows == reference);
  storage::ResultStore disturbed(database), undisturbed(harness.file("reference.db").string());
  const auto a = disturbed.point_summaries(id), b = undisturbed.point_summaries(1);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].trials, b[i].trials);
    EXPECT_EQ(a[i].skids, b[i].skids);
    // Sums over the same values in the same order: equal to rounding (relative 1e-12).
    EXPECT_NEAR(a[i].rms_cog_lean_mean, b[i].rms_cog_lean_mean,
                1e-12 * std::abs(b[i].rms_cog_lean_mean));
  }
}

TEST(Runner, RestartedCoordinatorResumesWithoutRedoingTrials) {
  RunnerHarness harness;
  const int total = 4 * 500;
  const std::string spec =
      harness.write_file("spec.json", sweep_spec("kill-coordinator", 500, 4, 25));
  const std::string database = harness.file("sweep.db").string();
  protocol::ChildProcess& first = harness.start_coordinator(database, "coordinator-1.log");
  const std::vector<std::string> slow{"BIKEOFC_TESTING_TRIAL_SLEEP_US=3000"};
  protocol::ChildProcess& worker_1 = harness.start_worker(1, "worker-1.log", slow);
  protocol::ChildProcess& worker_2 = harness.start_worker(1, "worker-2.log", slow);
  const CommandResult submit =
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const std::int64_t id = first_id(submit.output);

  ASSERT_TRUE(wait_until([&] { return stored_trials(database, id) >= total / 4; }, seconds(60)));
  first.send_signal(SIGKILL);
  first.wait_for(seconds(5));
  const auto before = stored_row_identities(database, id);
  ASSERT_GT(before.size(), 0u);
  ASSERT_LT(before.size(), static_cast<std::size_t>(total)) << "the kill landed after the sweep";

  harness.start_coordinator(database, "coordinator-2.log");
  ASSERT_TRUE(wait_until([&] { return has_status(database, id, "done"); }, seconds(90)));
  const std::string log = harness.read_log("coordinator-2.log");
  EXPECT_NE(log.find("resuming experiment " + std::to_string(id) +
                     " (kill-coordinator): " + std::to_string(before.size()) + " of " +
                     std::to_string(total) + " trials stored, " +
                     std::to_string(total - static_cast<int>(before.size())) + " to run"),
            std::string::npos)
      << log;

  // No stored row was rewritten: same rowid and stored_at for every earlier row.
  const auto after = stored_row_identities(database, id);
  ASSERT_EQ(after.size(), static_cast<std::size_t>(total));
  std::size_t unchanged = 0;
  for (const auto& row : before) {
    const auto it = std::find_if(after.begin(), after.end(), [&](const auto& other) {
      return other.point == row.point && other.trial == row.trial;
    });
    ASSERT_NE(it, after.end());
    if (*it == row) ++unchanged;
  }
  EXPECT_EQ(unchanged, before.size());

  // The workers ran each trial once, plus what the killed coordinator lost: the jobs in
  // flight (2 slots x 25 trials, run or abandoned) and the results it had received but not
  // yet stored (50 ms of them, about one job per worker here; twice that allowed for a
  // coordinator descheduled on a busy machine). The exact check is the resume log above:
  // the restarted coordinator planned exactly the trials that were not stored.
  worker_1.stop();
  worker_2.stop();
  const std::int64_t executed = trials_executed_in_log(harness.read_log("worker-1.log")) +
                                trials_executed_in_log(harness.read_log("worker-2.log"));
  std::cout << "trials executed by the workers: " << executed << " for " << total << " trials\n";
  EXPECT_GE(executed, total);
  EXPECT_LE(executed, total + 2 * 25 + 2 * 2 * 25);

  EXPECT_TRUE(trial_rows(database, id) == reference_rows(harness, spec, "reference.db"));
}

struct BadSpec {
  std::string name;
  std::string spec;
  std::string field;  // must appear in the error message
};
void PrintTo(const BadSpec& bad, std::ostream* out) { *out << bad.name; }

class RunnerBadSpec : public ::testing::TestWithParam<BadSpec> {};

TEST_P(RunnerBadSpec, SubmitAndRunExitTwoNamingTheFieldAndStoreNothing) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("bad.json", GetParam().spec);
  const std::string database = harness.file("coordinator.db").string();
  harness.start_coordinator(database, "coordinator.log");

  const CommandResult submit =
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())});
  EXPECT_EQ(submit.exit_code, 2) << submit.output;
  EXPECT_NE(submit.output.find(GetParam().field), std::string::npos) << submit.output;

  // The coordinator validates again what it receives, whatever the client checked.
  const CommandResult unchecked = harness.run_cli(
      {"submit", spec, "--domain", std::to_string(harness.domain()), "--testing-skip-local-check"});
  EXPECT_EQ(unchecked.exit_code, 2) << unchecked.output;
  EXPECT_NE(unchecked.output.find(GetParam().field), std::string::npos) << unchecked.output;
  EXPECT_NE(unchecked.output.find("coordinator refused"), std::string::npos) << unchecked.output;
  EXPECT_FALSE(read_experiment(database, 1).has_value());
  storage::ResultStore store(database);
  EXPECT_TRUE(store.experiments().empty());

  const std::string run_database = harness.file("run.db").string();
  const CommandResult run = harness.run_cli({"run", spec, "--db", run_database, "--workers", "1"});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(GetParam().field), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(run_database));
}

INSTANTIATE_TEST_SUITE_P(
    Specs, RunnerBadSpec,
    ::testing::Values(
        BadSpec{
            "WrongType",
            R"({"name": "x", "model": "sdp", "trials": "many", "duration": 5, "dt": 0.01, "seed": 1})",
            "/trials"},
        BadSpec{
            "UnknownField",
            R"({"name": "x", "model": "sdp", "trails": 10, "duration": 5, "dt": 0.01, "seed": 1})",
            "/trails"},
        BadSpec{"OutOfRange",
                R"({"name": "x", "model": "sdp", "trials": 10, "duration": 5, "dt": 0.01, "seed": 1,
                    "sweep": {"speed_fraction": [1.0, -1.0]}})",
                "/sweep/speed_fraction/1"},
        BadSpec{
            "TooManyTrials",
            R"({"name": "x", "model": "sdp", "trials": 1000000, "duration": 5, "dt": 0.01, "seed": 1,
                    "sweep": {"speed_fraction": {"linspace": [0.9, 1.1, 11]}}})",
            "/trials"}),
    [](const auto& info) { return info.param.name; });

TEST(Runner, TwoExperimentsSubmittedAtOnceDoNotMix) {
  RunnerHarness harness;
  const std::string spec_a = harness.write_file("a.json", sweep_spec("a", 60, 3, 10, 1, 0.015));
  const std::string spec_b = harness.write_file("b.json", sweep_spec("b", 45, 2, 9, 2, 0.02));
  const std::string database = harness.file("both.db").string();
  harness.start_coordinator(database, "coordinator.log");
  harness.start_worker(1, "worker-1.log");
  harness.start_worker(1, "worker-2.log");
  const std::string domain = std::to_string(harness.domain());
  auto& submit_a = harness.start_cli({"submit", spec_a, "--domain", domain}, "submit-a.log");
  auto& submit_b = harness.start_cli({"submit", spec_b, "--domain", domain}, "submit-b.log");
  ASSERT_EQ(submit_a.wait_for(seconds(30)), 0);
  ASSERT_EQ(submit_b.wait_for(seconds(30)), 0);
  const std::int64_t id_a = first_id(harness.read_log("submit-a.log"));
  const std::int64_t id_b = first_id(harness.read_log("submit-b.log"));
  ASSERT_NE(id_a, id_b);
  ASSERT_TRUE(wait_until(
      [&] { return has_status(database, id_a, "done") && has_status(database, id_b, "done"); },
      seconds(60)));
  const auto rows_a = trial_rows(database, id_a);
  const auto rows_b = trial_rows(database, id_b);
  EXPECT_EQ(rows_a.size(), 180u);
  EXPECT_EQ(rows_b.size(), 90u);
  EXPECT_TRUE(rows_a == reference_rows(harness, spec_a, "a.db"));
  EXPECT_TRUE(rows_b == reference_rows(harness, spec_b, "b.db"));
}

TEST(Runner, WorkerWithAnotherCoreVersionGetsNoWork) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", sweep_spec("versions", 20, 2, 5));
  const std::string database = harness.file("sweep.db").string();
  harness.start_coordinator(database, "coordinator.log");
  harness.start_worker(1, "worker-other.log", {"BIKEOFC_TESTING_CORE_VERSION=0.0.0-other"});
  const CommandResult submit =
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const std::int64_t id = first_id(submit.output);
  ASSERT_TRUE(wait_until(
      [&] {
        return harness.read_log("worker-other.log").find("rejected by coordinator") !=
               std::string::npos;
      },
      seconds(10)));
  EXPECT_NE(harness.read_log("worker-other.log").find("core version 0.0.0-other differs"),
            std::string::npos);
  EXPECT_NE(harness.read_log("coordinator.log").find("rejecting worker"), std::string::npos);
  std::this_thread::sleep_for(seconds(1));
  EXPECT_EQ(stored_trials(database, id), 0);
  // Visible, with the reason, in status and workers (issue 28).
  const std::string domain = std::to_string(harness.domain());
  const CommandResult status = harness.run_cli({"status", "--domain", domain});
  EXPECT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("refused worker "), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("core version 0.0.0-other differs"), std::string::npos)
      << status.output;
  const CommandResult workers = harness.run_cli({"workers", "--domain", domain});
  EXPECT_EQ(workers.exit_code, 0) << workers.output;
  EXPECT_NE(workers.output.find("refused"), std::string::npos) << workers.output;
  EXPECT_NE(workers.output.find("core version 0.0.0-other differs"), std::string::npos)
      << workers.output;

  protocol::ChildProcess& good = harness.start_worker(1, "worker-good.log");
  ASSERT_TRUE(wait_until([&] { return has_status(database, id, "done"); }, seconds(30)));
  storage::ResultStore store(database);
  for (const auto& trial : store.trials(id)) {
    ASSERT_EQ(trial.worker, protocol::host_name() + ":" + std::to_string(good.pid()));
  }
  EXPECT_EQ(trials_executed_in_log(harness.read_log("worker-other.log")), 0);
}

TEST(Runner, StatusShowsProgressAndCancelStopsTheExperiment) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", sweep_spec("cancel-me", 500, 2, 10));
  const std::string database = harness.file("sweep.db").string();
  const std::string domain = std::to_string(harness.domain());
  harness.start_coordinator(database, "coordinator.log");
  harness.start_worker(1, "worker.log", {"BIKEOFC_TESTING_TRIAL_SLEEP_US=5000"});
  const CommandResult submit =
      harness.run_cli({"submit", spec, "--domain", domain, "--format", "json"});
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const std::int64_t id =
      nlohmann::json::parse(submit.output).at("experiments").at(0).get<std::int64_t>();
  ASSERT_TRUE(wait_until([&] { return stored_trials(database, id) > 0; }, seconds(20)));

  const CommandResult status =
      harness.run_cli({"status", std::to_string(id), "--domain", domain, "--format", "json"});
  ASSERT_EQ(status.exit_code, 0) << status.output;
  const auto document = nlohmann::json::parse(status.output);  // one array, one experiment
  ASSERT_EQ(document.size(), 1u) << status.output;
  const auto& line = document.at(0);
  EXPECT_EQ(line.at("id"), id);
  EXPECT_EQ(line.at("status"), "running");
  EXPECT_EQ(line.at("results_total"), 1000);
  EXPECT_GT(line.at("results_done").get<std::int64_t>(), 0);
  EXPECT_EQ(line.at("workers"), 1);
  ASSERT_TRUE(line.contains("eta_seconds")) << status.output;  // null until a rate is measured
  const CommandResult offline = harness.run_cli({"status", "--db", database});
  EXPECT_EQ(offline.exit_code, 0) << offline.output;
  EXPECT_NE(offline.output.find("cancel-me"), std::string::npos) << offline.output;

  const CommandResult cancel =
      harness.run_cli({"cancel", std::to_string(id), "--domain", domain, "--format", "json"});
  ASSERT_EQ(cancel.exit_code, 0) << cancel.output;
  const auto cancelled = nlohmann::json::parse(cancel.output);
  EXPECT_EQ(cancelled.at("id"), id);
  EXPECT_EQ(cancelled.at("status"), "cancelled");
  EXPECT_EQ(cancelled.at("results"), "trials");
  EXPECT_TRUE(has_status(database, id, "cancelled"));
  const std::int64_t at_cancel = stored_trials(database, id);
  std::this_thread::sleep_for(milliseconds(500));
  EXPECT_EQ(stored_trials(database, id), at_cancel);  // results of running jobs are dropped
  EXPECT_LT(at_cancel, 1000);
  EXPECT_EQ(harness.run_cli({"cancel", std::to_string(id), "--domain", domain}).exit_code, 2);
  EXPECT_EQ(harness.run_cli({"cancel", "99", "--domain", domain}).exit_code, 2);
}

TEST(Runner, FailingJobIsRetriedThenRecordedAsFailed) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", sweep_spec("failing", 20, 3, 10));
  const std::string database = harness.file("sweep.db").string();
  harness.start_coordinator(database, "coordinator.log");
  harness.start_worker(1, "worker-1.log", {"BIKEOFC_TESTING_FAIL_POINT=1"});
  harness.start_worker(1, "worker-2.log", {"BIKEOFC_TESTING_FAIL_POINT=1"});
  const CommandResult submit =
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const std::int64_t id = first_id(submit.output);
  ASSERT_TRUE(wait_until([&] { return has_status(database, id, "failed"); }, seconds(30)));
  const auto row = read_experiment(database, id);
  EXPECT_EQ(row->results_done, 40);    // points 0 and 2
  EXPECT_EQ(row->results_failed, 20);  // point 1, after 3 attempts
  const std::string log = harness.read_log("coordinator.log");
  EXPECT_NE(log.find("attempt 2 of 3"), std::string::npos) << log;
  EXPECT_NE(log.find("failed for good after 3 attempts"), std::string::npos) << log;
  EXPECT_NE(log.find("testing failure"), std::string::npos) << log;
  // The running coordinator says why, in its status reply (text and JSON).
  const std::string domain = std::to_string(harness.domain());
  const CommandResult live = harness.run_cli({"status", std::to_string(id), "--domain", domain});
  EXPECT_EQ(live.exit_code, 0) << live.output;
  EXPECT_NE(live.output.find("20 trials at 1 point (point 1): "), std::string::npos) << live.output;
  EXPECT_NE(live.output.find("testing failure"), std::string::npos) << live.output;
  const CommandResult live_json =
      harness.run_cli({"status", std::to_string(id), "--domain", domain, "--format", "json"});
  ASSERT_EQ(live_json.exit_code, 0) << live_json.output;
  const auto failed = nlohmann::json::parse(live_json.output).at(0).at("failed_jobs");
  ASSERT_FALSE(failed.empty()) << live_json.output;
  for (const auto& job : failed) {
    EXPECT_EQ(job.at("point"), 1);
    EXPECT_NE(job.at("error").get<std::string>().find("testing failure"), std::string::npos);
  }
  // The command line says why, from the failed_jobs table.
  for (const char* command : {"results", "status"}) {
    const CommandResult why = harness.run_cli({command, std::to_string(id), "--db", database});
    EXPECT_EQ(why.exit_code, 0) << why.output;
    EXPECT_NE(why.output.find("20 trials at 1 point (point 1): "), std::string::npos)
        << command << ": " << why.output;
    EXPECT_NE(why.output.find("testing failure"), std::string::npos) << why.output;
  }
}

}  // namespace
}  // namespace bikeofc::testing
