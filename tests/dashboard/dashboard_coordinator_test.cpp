// `bikeofc-coordinator --http 0`: the same dashboard from the live coordinator of a
// deployment (own DDS domain, RunnerHarness): the workers it knows, an experiment's rate
// while it runs, and a cancel that the coordinator carries out.

#include <gtest/gtest.h>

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
