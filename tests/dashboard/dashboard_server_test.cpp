// The dashboard's HTTP server over a source written for the test: routes, statuses, and
// what it does with the source's errors. Real requests on a free loopback port.

#include "bikeofc/dashboard/dashboard_server.hpp"

#include <gtest/gtest.h>
#include <httplib.h>

#include <stdexcept>
#include <thread>

namespace {

using nlohmann::json;

class ScriptedSource : public bikeofc::dashboard::DashboardSource {
 public:
  json experiments() override { return json::array({{{"id", 1}, {"status", "running"}}}); }
  json workers() override {
    if (coordinator_gone) throw std::runtime_error("coordinator: no answer within 5 s");
    return json::array({{{"name", "host-a:1"}, {"slots", 2}}});
  }
  json failures() override { return {{"failed_jobs", json::array()}, {"stuck_jobs", nullptr}}; }
  std::optional<json> points(std::int64_t id) override {
    if (id != 1) return std::nullopt;
    return json{{"experiment", {{"id", 1}}}, {"points", json::array()}};
  }
  std::vector<std::string> kind_views() const override { return {"thresholds", "boundaries"}; }
  // Experiment 1 is a trials experiment, 2 a threshold experiment.
  std::optional<json> kind_view(const std::string& view, std::int64_t id) override {
    if (view != "thresholds") return std::nullopt;
    if (id == 1) throw std::invalid_argument("experiment 1 is a trials experiment");
    if (id != 2) return std::nullopt;
    return json{{"experiment", {{"id", 2}}}, {"thresholds", json::array({{{"edge", "single"}}})}};
  }
  std::optional<std::string> read_only_reason() const override {
    if (read_only) return "read-only: a database";
    return std::nullopt;
  }
  json cancel(std::int64_t id) override {
    if (id != 1) throw std::invalid_argument("experiment " + std::to_string(id) + " is done");
    cancelled.push_back(id);
    return {{"cancelled", id}};
  }
  bool read_only = false;
  bool coordinator_gone = false;
  std::vector<std::int64_t> cancelled;
};

class DashboardServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<bikeofc::dashboard::DashboardServer>(source_, "127.0.0.1", 0);
    thread_ = std::thread([this] { server_->serve(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
    for (int i = 0; i < 100 && !client_->Get("/api/experiments"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  void TearDown() override {
    server_->stop();
    thread_.join();
  }
  ScriptedSource source_;
  std::unique_ptr<bikeofc::dashboard::DashboardServer> server_;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(DashboardServerTest, PicksAFreePortAndNamesItInTheUrl) {
  EXPECT_GT(server_->port(), 0);
  EXPECT_EQ(server_->url(), "http://127.0.0.1:" + std::to_string(server_->port()) + "/");
}

TEST_F(DashboardServerTest, ServesThePageAndTheSourcesJson) {
  const auto page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<title>bikeofc dashboard</title>"), std::string::npos);
  const auto experiments = client_->Get("/api/experiments");
  ASSERT_TRUE(experiments);
  EXPECT_EQ(experiments->status, 200);
  EXPECT_EQ(experiments->get_header_value("Content-Type"), "application/json");
  const json body = json::parse(experiments->body);
  EXPECT_EQ(body["experiments"][0]["status"], "running");
  EXPECT_TRUE(body["read_only"].is_null());
  EXPECT_EQ(json::parse(client_->Get("/api/workers")->body)["workers"][0]["slots"], 2);
}

TEST_F(DashboardServerTest, AnUnknownExperimentIs404) {
  const auto known = client_->Get("/api/experiments/1/points");
  ASSERT_TRUE(known);
  EXPECT_EQ(known->status, 200);
  const auto unknown = client_->Get("/api/experiments/7/points");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_EQ(json::parse(unknown->body)["error"], "no experiment 7");
}

TEST_F(DashboardServerTest, ThresholdsAreServedOrRefusedAsTheSourceSays) {
  const auto thresholds = client_->Get("/api/experiments/2/thresholds");
  ASSERT_TRUE(thresholds);
  EXPECT_EQ(thresholds->status, 200);
  EXPECT_EQ(json::parse(thresholds->body)["thresholds"][0]["edge"], "single");
  const auto other_kind = client_->Get("/api/experiments/1/thresholds");
  ASSERT_TRUE(other_kind);
  EXPECT_EQ(other_kind->status, 400);
  EXPECT_EQ(json::parse(other_kind->body)["error"], "experiment 1 is a trials experiment");
  const auto unknown = client_->Get("/api/experiments/7/thresholds");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_EQ(json::parse(unknown->body)["error"], "no experiment 7");
}

TEST_F(DashboardServerTest, CancelReachesTheSourceUnlessReadOnly) {
  const auto done = client_->Post("/api/experiments/1/cancel");
  ASSERT_TRUE(done);
  EXPECT_EQ(done->status, 200);
  EXPECT_EQ(source_.cancelled, std::vector<std::int64_t>{1});
  const auto refused = client_->Post("/api/experiments/2/cancel");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 400);
  EXPECT_EQ(json::parse(refused->body)["error"], "experiment 2 is done");
  source_.read_only = true;
  const auto read_only = client_->Post("/api/experiments/1/cancel");
  ASSERT_TRUE(read_only);
  EXPECT_EQ(read_only->status, 403);
  EXPECT_EQ(json::parse(read_only->body)["error"], "read-only: a database");
  EXPECT_EQ(source_.cancelled.size(), 1u);
}

TEST_F(DashboardServerTest, ASourceThatFailsIs503WithItsMessage) {
  source_.coordinator_gone = true;
  const auto workers = client_->Get("/api/workers");
  ASSERT_TRUE(workers);
  EXPECT_EQ(workers->status, 503);
  EXPECT_EQ(json::parse(workers->body)["error"], "coordinator: no answer within 5 s");
}

TEST(DashboardServer, APortInUseIsRefusedNamingIt) {
  ScriptedSource source;
  bikeofc::dashboard::DashboardServer first(source, "127.0.0.1", 0);
  try {
    bikeofc::dashboard::DashboardServer second(source, "127.0.0.1", first.port());
    FAIL() << "bound a port in use";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("127.0.0.1:" + std::to_string(first.port())),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
