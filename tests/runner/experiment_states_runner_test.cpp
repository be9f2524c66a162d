// States that never contradict (issue 33 item 4), with the real binaries on loopback DDS: a
// finished spec run or submitted again is answered with its experiment ("already done"), not
// a duplicate (--new makes one); a run stopped by Ctrl-C and a killed coordinator leave
// experiments that read interrupted, not running; a resumed experiment that succeeded has no
// failures left; `workers` counts each worker's trials as its results arrive.

#include <gtest/gtest.h>

#include <csignal>
#include <nlohmann/json.hpp>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

std::size_t experiment_count(const std::string& database) {
  return storage::ResultStore(database, storage::OpenMode::read_only).experiments().size();
}

/// The first object of `bikeofc ARGS --format json` (an array), or null.
nlohmann::json first_json(RunnerHarness& harness, std::vector<std::string> args) {
  args.insert(args.end(), {"--format", "json"});
  const CommandResult result = harness.run_cli(args);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  const auto parsed = nlohmann::json::parse(result.output, nullptr, false);
  return parsed.is_array() && !parsed.empty() ? parsed[0] : nlohmann::json();
}

TEST(ExperimentStatesRunner, RunningAFinishedSpecAgainPrintsItsResultsInsteadOfADuplicate) {
  RunnerHarness harness;
  const std::string spec_text = sweep_spec("again", 4, 2, 2);
  const std::string spec = harness.write_file("spec.json", spec_text);
  const std::string database = harness.file("again.db").string();
  const std::vector<std::string> run{
      "run",       spec, "--db",     database,
      "--workers", "1",  "--domain", std::to_string(harness.domain()),
      "--quiet"};
  const CommandResult first = harness.run_cli(run);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const CommandResult again = harness.run_cli(run);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("already done: experiment 1"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("experiment 1 \"again\": done, 8 of 8 trials stored"),
            std::string::npos)
      << again.output;
  EXPECT_EQ(again.output.find("DDS domain"), std::string::npos)
      << "nothing to run, so no services start:\n"
      << again.output;
  EXPECT_EQ(experiment_count(database), 1u);
  // The same spec naming its schema for an editor: "$schema" is not part of its hash.
  nlohmann::json with_schema = nlohmann::json::parse(spec_text);
  with_schema["$schema"] = "schemas/experiment.schema.json";
  std::vector<std::string> run_schema = run;
  run_schema[1] = harness.write_file("schema.json", with_schema.dump());
  const CommandResult schema = harness.run_cli(run_schema);
  EXPECT_NE(schema.output.find("already done: experiment 1"), std::string::npos) << schema.output;
  EXPECT_EQ(experiment_count(database), 1u);
  // --new runs a copy, as before.
  std::vector<std::string> run_new = run;
  run_new.push_back("--new");
  const CommandResult copy = harness.run_cli(run_new);
  ASSERT_EQ(copy.exit_code, 0) << copy.output;
  EXPECT_EQ(copy.output.find("already done"), std::string::npos) << copy.output;
  EXPECT_EQ(experiment_count(database), 2u);
}

TEST(ExperimentStatesRunner, SubmittingAFinishedSpecAgainAnswersWithItsExperiment) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", sweep_spec("again", 4, 2, 2));
  const std::string database = harness.file("service.db").string();
  const std::string domain = std::to_string(harness.domain());
  harness.start_coordinator(database, "coordinator.log");
  harness.start_worker(2, "worker.log");
  const CommandResult submitted = harness.run_cli({"submit", spec, "--domain", domain});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  ASSERT_EQ(submitted.output, "1\n");
  ASSERT_TRUE(wait_until([&] { return has_status(database, 1, "done"); }, seconds(60)));
  // `workers` counts the trials as their results arrive, not when a worker next reports.
  const CommandResult workers =
      harness.run_cli({"workers", "--domain", domain, "--format", "json"});
  ASSERT_EQ(workers.exit_code, 0) << workers.output;
  const auto listed = nlohmann::json::parse(workers.output);
  ASSERT_EQ(listed.size(), 1u) << workers.output;
  EXPECT_EQ(listed[0].value("trials", -1), 8) << workers.output;
  EXPECT_EQ(listed[0].value("analyses", -1), 0) << workers.output;
  EXPECT_EQ(listed[0].value("jobs_done", -1), 4) << workers.output;
  const CommandResult table = harness.run_cli({"workers", "--domain", domain});
  EXPECT_NE(table.output.find("TRIALS"), std::string::npos) << table.output;

  const CommandResult again = harness.run_cli({"submit", spec, "--domain", domain});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("already done: experiment 1\n"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("experiment 1 \"again\": done, 8 of 8 trials stored"),
            std::string::npos)
      << again.output;
  const CommandResult json =
      harness.run_cli({"submit", spec, "--domain", domain, "--format", "json"});
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto answer = nlohmann::json::parse(json.output);
  EXPECT_EQ(answer["experiments"], nlohmann::json::array({1}));
  EXPECT_EQ(answer["already_done"], nlohmann::json::array({1}));
  EXPECT_EQ(experiment_count(database), 1u);
  const CommandResult copy = harness.run_cli({"submit", spec, "--domain", domain, "--new"});
  ASSERT_EQ(copy.exit_code, 0) << copy.output;
  EXPECT_EQ(copy.output, "2\n");
  EXPECT_EQ(experiment_count(database), 2u);
}

TEST(ExperimentStatesRunner, ACtrlCOfRunAndAKilledCoordinatorLeaveItInterruptedNotRunning) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", sweep_spec("stopped", 100, 4, 4));
  const std::string database = harness.file("stopped.db").string();
  const std::vector<std::string> slow{"BIKEOFC_TESTING_TRIAL_SLEEP_US=10000"};
  protocol::ChildProcess& run =
      harness.start_cli({"run", spec, "--db", database, "--workers", "1", "--threads-per-worker",
                         "1", "--domain", std::to_string(harness.domain()), "--quiet"},
                        "run.log", slow);
  ASSERT_TRUE(wait_until([&] { return stored_trials(database, 1) >= 8; }, seconds(60)))
      << harness.read_log("run.log");
  run.send_signal(SIGINT);
  ASSERT_EQ(run.wait_for(seconds(30)), 130) << harness.read_log("run.log");
  ASSERT_LT(stored_trials(database, 1), 400) << "the sweep ended before the interrupt";
  EXPECT_EQ(first_json(harness, {"experiments", "--db", database})["status"], "interrupted");
  EXPECT_EQ(first_json(harness, {"status", "--db", database})["status"], "interrupted");
  const CommandResult results = harness.run_cli({"results", "1", "--db", database});
  EXPECT_NE(results.output.find("\"stopped\": interrupted, "), std::string::npos) << results.output;

  // A service coordinator resumes it (running while it does), then is killed.
  protocol::ChildProcess& coordinator = harness.start_coordinator(database, "coordinator.log");
  harness.start_worker(1, "worker.log", slow);
  const std::int64_t before = stored_trials(database, 1);
  ASSERT_TRUE(wait_until([&] { return stored_trials(database, 1) > before; }, seconds(60)))
      << harness.read_log("coordinator.log");
  EXPECT_EQ(first_json(harness, {"experiments", "--db", database})["status"], "running");
  coordinator.send_signal(SIGKILL);
  coordinator.wait_for(seconds(10));
  EXPECT_EQ(first_json(harness, {"experiments", "--db", database})["status"], "interrupted");
  EXPECT_EQ(first_json(harness, {"status", "--db", database})["status"], "interrupted");
}

TEST(ExperimentStatesRunner, AResumedExperimentThatSucceededHasNoFailuresLeft) {
  RunnerHarness harness;
  const std::string spec = harness.write_file("spec.json", sweep_spec("flaky", 4, 2, 2));
  const std::string database = harness.file("flaky.db").string();
  const std::vector<std::string> run{
      "run",       spec, "--db",     database,
      "--workers", "1",  "--domain", std::to_string(harness.domain()),
      "--quiet"};
  // Every trial of point 1 fails on this run's workers: 4 trials failed, after their attempts.
  const CommandResult failing = harness.run_cli(run, {"BIKEOFC_TESTING_FAIL_POINT=1"});
  ASSERT_EQ(failing.exit_code, 1) << failing.output;
  const nlohmann::json failed = first_json(harness, {"status", "--db", database});
  EXPECT_EQ(failed["status"], "failed");
  EXPECT_EQ(failed["results_failed"], 4);

  const CommandResult resumed = harness.run_cli(run);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("continuing experiment 1"), std::string::npos) << resumed.output;
  EXPECT_NE(resumed.output.find("\"flaky\": done, 8 of 8 trials stored, 4 retried\n"),
            std::string::npos)
      << resumed.output;
  const nlohmann::json done = first_json(harness, {"status", "--db", database});
  EXPECT_EQ(done["status"], "done");
  EXPECT_EQ(done["results_failed"], 0) << done.dump();
  EXPECT_EQ(done["results_retried"], 4) << done.dump();
  EXPECT_FALSE(done.contains("failed_jobs")) << done.dump();
  const CommandResult table = harness.run_cli({"status", "--db", database});
  EXPECT_EQ(table.output.find("failed jobs"), std::string::npos) << table.output;
}

}  // namespace
}  // namespace bikeofc::testing
