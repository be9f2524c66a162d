// Private by construction (issue 10): every `bikeofc run` is a deployment of its own (a
// fresh random name: its discovery tag and partitions), on loopback only. Two runs forced
// onto one domain never meet, and an outsider on that domain (dds_outsider: built from the
// IDL alone) discovers nothing of them; the same outsider told a deployment's tag does
// discover it, so the nothing is the tag's doing and not a blind outsider's.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "bikeofc/storage/result_store.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

/// An SDP sweep of 3 points x `trials` trials of `duration` s, named `name`.
std::string spec(const std::string& name, int trials, double duration) {
  return nlohmann::json{{"name", name},
                        {"model", "sdp"},
                        {"trials", trials},
                        {"duration", duration},
                        {"dt", 0.01},
                        {"seed", 1},
                        {"parameters", {{"noise", 0.015}}},
                        {"sweep", {{"speed_fraction", {0.9, 1.0, 1.1}}}}}
      .dump();
}

std::vector<std::string> experiment_names(const std::string& database) {
  storage::ResultStore store(database);
  std::vector<std::string> names;
  for (const auto& row : store.experiments())
    names.push_back(row.name + ":" + std::string(storage::to_string(row.status)));
  return names;
}

/// The outsider's report: its JSON line, after SIGTERM.
nlohmann::json outsider_report(RunnerHarness& harness, protocol::ChildProcess& outsider,
                               const std::string& log) {
  outsider.stop(std::chrono::seconds(10));
  std::istringstream lines(harness.read_log(log));
  nlohmann::json found;
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty() && line.front() == '{') found = nlohmann::json::parse(line, nullptr, false);
  }
  if (!found.is_object()) ADD_FAILURE() << log << " has no report: " << harness.read_log(log);
  return found;
}

protocol::ChildProcess start_outsider(RunnerHarness& harness, const std::string& log,
                                      const std::vector<std::string>& extra_arguments = {}) {
  std::vector<std::string> argv{BIKEOFC_TEST_OUTSIDER, "--domain",
                                std::to_string(harness.domain())};
  argv.insert(argv.end(), extra_arguments.begin(), extra_arguments.end());
  protocol::ChildProcess outsider(argv, harness.file(log).string(), harness.environment());
  EXPECT_TRUE(
      wait_until([&] { return harness.read_log(log).find("listening") != std::string::npos; },
                 std::chrono::seconds(10)));
  return outsider;
}

TEST(PrivateRun, TwoRunsForcedOntoOneDomainEachStoreOnlyTheirOwnExperiment) {
  RunnerHarness harness;
  const std::string domain = std::to_string(harness.domain());
  const std::string spec_a = harness.write_file("A.json", spec("experiment-a", 200, 10));
  const std::string spec_b = harness.write_file("B.json", spec("experiment-b", 200, 10));
  const std::string db_a = harness.file("runA.db").string(),
                    db_b = harness.file("runB.db").string();
  // The reproduction: before, run B's experiment landed in runA.db and B never ended.
  auto& run_a = harness.start_cli(
      {"run", spec_a, "--db", db_a, "--domain", domain, "--workers", "1", "--quiet"}, "run-a.log");
  auto& run_b = harness.start_cli(
      {"run", spec_b, "--db", db_b, "--domain", domain, "--workers", "1", "--quiet"}, "run-b.log");
  EXPECT_EQ(run_a.wait_for(std::chrono::seconds(100)), 0) << harness.read_log("run-a.log");
  EXPECT_EQ(run_b.wait_for(std::chrono::seconds(100)), 0) << harness.read_log("run-b.log");
  EXPECT_EQ(experiment_names(db_a), std::vector<std::string>{"experiment-a:done"});
  EXPECT_EQ(experiment_names(db_b), std::vector<std::string>{"experiment-b:done"});
}

TEST(PrivateRun, AnOutsiderOnTheDomainOfARunDiscoversNothing) {
  RunnerHarness harness;
  auto outsider = start_outsider(harness, "outsider.log");
  const std::string spec_file = harness.write_file("sweep.json", spec("watched", 200, 10));
  const CommandResult run =
      harness.run_cli({"run", spec_file, "--db", harness.file("run.db").string(), "--domain",
                       std::to_string(harness.domain()), "--workers", "1", "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json report = outsider_report(harness, outsider, "outsider.log");
  EXPECT_EQ(report.value("participants", -1), 0) << report.dump();
  EXPECT_EQ(report.value("writers", -1), 0) << report.dump();
  EXPECT_EQ(report.value("readers", -1), 0) << report.dump();
  EXPECT_EQ(report.value("samples", -1), 0) << report.dump();
}

TEST(PrivateRun, AnOutsiderDiscoversADeploymentOnlyWhenItKnowsItsTag) {
  RunnerHarness harness;
  const std::string domain = std::to_string(harness.domain());
  protocol::ChildProcess coordinator(
      {BIKEOFC_TEST_COORDINATOR, "--db", harness.file("c.db").string(), "--deployment", "known",
       "--domain", domain},
      harness.file("coordinator.log").string(), harness.environment());
  ASSERT_TRUE(wait_until(
      [&] {
        return harness.read_log("coordinator.log").find("the only coordinator") !=
               std::string::npos;
      },
      std::chrono::seconds(20)))
      << harness.read_log("coordinator.log");
  auto blind = start_outsider(harness, "blind.log");
  auto told = start_outsider(harness, "told.log", {"--tag", "known"});
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const nlohmann::json without_tag = outsider_report(harness, blind, "blind.log");
  const nlohmann::json with_tag = outsider_report(harness, told, "told.log");
  EXPECT_EQ(without_tag.value("participants", -1), 0) << without_tag.dump();
  EXPECT_EQ(without_tag.value("writers", -1), 0) << without_tag.dump();
  // The control: with the tag, the coordinator's participants and topics are in view (and
  // its announcement, which is why the tag alone is no security: deploy/README.md).
  EXPECT_GE(with_tag.value("participants", 0), 1) << with_tag.dump();
  const auto topics = with_tag.value("topics", std::vector<std::string>{});
  EXPECT_NE(std::find(topics.begin(), topics.end(), "bikeofc_request"), topics.end())
      << with_tag.dump();
  EXPECT_GE(with_tag.value("samples", 0), 1) << with_tag.dump();
}

}  // namespace
}  // namespace bikeofc::testing
