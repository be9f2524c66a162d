// `bikeofc-coordinator --http 0`: the same dashboard from the live coordinator of a
// deployment (own DDS domain, RunnerHarness): the workers it knows, an experiment's rate
// while it runs, and a cancel that the coordinator carries out. And `bikeofc dashboard` with no
// argument: beside a coordinator it reads the database the coordinator announces; with
// nothing named, ./bikeofc.db, or it says what to pass.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "dashboard_process.hpp"
#include "runner_harness.hpp"

// After Eigen (through runner_harness.hpp): httplib.h brings <resolv.h>, whose `_res`
// macro breaks Eigen's parameters of that name.
#include <httplib.h>

namespace {

using bikeofc::testing::RunnerHarness;
using nlohmann::json;

TEST(DashboardFromCoordinator, ShowsWorkersAndRateAndCancels) {
  RunnerHarness harness;
  const std::string database = harness.file("c.db").string();
  auto& coordinator = harness.start_child({BIKEOFC_TEST_COORDINATOR, "--db", database, "--domain",
                                           std::to_string(harness.domain()), "--http", "0"},
                                          "coordinator.log");
  const int port = wait_for_dashboard_port(harness.file("coordinator.log").string(), coordinator);
  harness.start_worker(1, "worker.log");
  // Long enough to be running when cancelled: 8 points of 20,000 trials of 30 s.
  const auto spec = harness.write_file(
      "spec.json", R"({"name": "to-cancel", "model": "sdp", "trials": 20000, "duration": 30,
        "dt": 0.01, "seed": 3, "sweep": {"speed_fraction": [0.95, 0.96, 0.97, 0.98, 0.99, 1.0,
        1.01, 1.02]}})");
  const auto submitted =
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;

  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(10);
  json experiment;
  ASSERT_TRUE(bikeofc::testing::wait_until(
      [&] {
        const auto answer = client.Get("/api/experiments");
        if (!answer || answer->status != 200) return false;
        const json body = json::parse(answer->body);
        if (body["experiments"].empty()) return false;
        experiment = body["experiments"][0];
        return experiment.value("rate", 0.0) > 0;
      },
      std::chrono::seconds(30)))
      << experiment.dump() << harness.read_log("coordinator.log");
  EXPECT_EQ(experiment["status"], "running");
  EXPECT_GT(experiment["eta_seconds"].get<double>(), 0);
  EXPECT_EQ(experiment["workers"], 1);

  const auto workers = client.Get("/api/workers");
  ASSERT_TRUE(workers);
  ASSERT_EQ(workers->status, 200) << workers->body;
  const json list = json::parse(workers->body)["workers"];
  ASSERT_EQ(list.size(), 1u) << list.dump();
  EXPECT_EQ(list[0]["slots"], 1);
  EXPECT_FALSE(list[0]["host"].get<std::string>().empty());
  const auto failures = client.Get("/api/failures");
  ASSERT_TRUE(failures);
  EXPECT_TRUE(json::parse(failures->body)["stuck_jobs"].is_array());

  const auto cancelled = client.Post("/api/experiments/1/cancel");
  ASSERT_TRUE(cancelled);
  EXPECT_EQ(cancelled->status, 200) << cancelled->body;
  EXPECT_EQ(json::parse(cancelled->body)["cancelled"], 1);
  EXPECT_TRUE(bikeofc::testing::has_status(database, 1, "cancelled"));
  const auto again = client.Post("/api/experiments/1/cancel");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 400) << again->body;  // the coordinator refuses: not running
}

}  // namespace

namespace {

/// `bikeofc dashboard ARGS` run by the shell in `directory` with the BIKEOFC_ settings of the
/// test's environment removed and no per-user default deployment: a user who names nothing.
std::vector<std::string> dashboard_naming_nothing(const RunnerHarness& harness,
                                                  const std::string& directory,
                                                  const std::string& args) {
  return {"/bin/sh", "-c",
          "cd '" + directory +
              "' && exec env -u BIKEOFC_DEPLOYMENT -u BIKEOFC_DOMAIN -u BIKEOFC_ENV " +
              "XDG_CONFIG_HOME='" + harness.file("no-config").string() + "' " + BIKEOFC_TEST_CLI +
              " dashboard " + args};
}

// `bikeofc dashboard` with no argument, as the README's service example runs it (the
// deployment in the environment): it reads the database the coordinator announces, here
// given relative to the coordinator's own working directory.
TEST(DashboardCommandDefaults, FindsTheCoordinatorsDatabaseWithoutDb) {
  RunnerHarness harness;
  const std::filesystem::path home = harness.file("coordinator-home");
  std::filesystem::create_directories(home);
  const std::string domain = std::to_string(harness.domain());
  harness.start_child({"/bin/sh", "-c",
                       "cd '" + home.string() + "' && exec " + BIKEOFC_TEST_COORDINATOR +
                           " --db lab.db --domain " + domain},
                      "coordinator.log");
  harness.start_worker(1, "worker.log");
  const auto spec = harness.write_file("spec.json", bikeofc::testing::sweep_spec("found", 4, 2, 2));
  const auto submitted = harness.run_cli({"submit", spec, "--domain", domain});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  const std::string database = (home / "lab.db").string();
  ASSERT_TRUE(bikeofc::testing::wait_until(
      [&] { return bikeofc::testing::has_status(database, 1, "done"); }, std::chrono::seconds(60)))
      << harness.read_log("coordinator.log");

  DashboardProcess dashboard({}, harness.file("dashboard.log").string(),
                             harness.environment({"BIKEOFC_DOMAIN=" + domain}));
  const std::string log = read_text(dashboard.log);
  EXPECT_NE(log.find("database " + std::filesystem::canonical(database).string() +
                     " as its coordinator announces it"),
            std::string::npos)
      << log;
  httplib::Client client("127.0.0.1", dashboard.port);
  client.set_read_timeout(10);
  const auto points = client.Get("/api/experiments/1/points");
  ASSERT_TRUE(points);
  ASSERT_EQ(points->status, 200) << points->body;
  EXPECT_EQ(json::parse(points->body)["points"].size(), 2u);
}

TEST(DashboardCommandDefaults, NamingNothingReadsBikeofcDbHereOrSaysWhatToPass) {
  RunnerHarness harness;
  const std::filesystem::path empty = harness.file("empty"), run = harness.file("after-run");
  std::filesystem::create_directories(empty);
  std::filesystem::create_directories(run);
  auto& refused = harness.start_child(dashboard_naming_nothing(harness, empty.string(), "--port 0"),
                                      "refused.log");
  EXPECT_EQ(refused.wait_for(std::chrono::seconds(20)), 2);
  const std::string said = harness.read_log("refused.log");
  for (const char* what : {"no database and no deployment", "--db FILE", "bikeofc.db",
                           "--deployment NAME", "BIKEOFC_DEPLOYMENT"})
    EXPECT_NE(said.find(what), std::string::npos) << what << " not in: " << said;

  {
    bikeofc::storage::ResultStore store((run / "bikeofc.db").string());
  }  // as `bikeofc run` leaves it
  auto& reading = harness.start_child(dashboard_naming_nothing(harness, run.string(), "--port 0"),
                                      "reading.log");
  const int port = wait_for_dashboard_port(harness.file("reading.log").string(), reading);
  EXPECT_NE(harness.read_log("reading.log")
                .find("(database bikeofc.db, read-only (bikeofc run's default))"),
            std::string::npos)
      << harness.read_log("reading.log");
  httplib::Client client("127.0.0.1", port);
  const auto experiments = client.Get("/api/experiments");
  ASSERT_TRUE(experiments);
  EXPECT_EQ(experiments->status, 200) << experiments->body;
}

}  // namespace
