// A transient fault is waited out, not fatal (issue 28): another process holding a write
// transaction on the result database for 15 s (a `sqlite3` shell left open in BEGIN
// IMMEDIATE, here a real second SQLite connection) delays a running sweep, which then
// completes; nothing fails, and the coordinator's log says what it waited for. Meanwhile the
// coordinator's main loop, waiting for the lock, answers status within a second, saying that
// it waits for the database (the statement's back-off serves requests between its tries).

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

TEST(RunnerIntegrity, AForeignWriteLockOfFifteenSecondsDelaysAnExperimentAndDoesNotFailIt) {
  RunnerHarness harness;
  const std::string database = harness.file("busy.db").string();
  harness.start_coordinator(database, "coordinator.log");
  harness.start_worker(2, "worker.log", {"BIKEOFC_TESTING_TRIAL_SLEEP_US=20000"});
  const std::string spec = harness.write_file("spec.json", sweep_spec("busy", 50, 4, 5));
  ASSERT_EQ(
      harness.run_cli({"submit", spec, "--domain", std::to_string(harness.domain())}).exit_code, 0);
  ASSERT_TRUE(wait_until([&] { return stored_trials(database, 1) > 0; }, seconds(60)))
      << harness.read_log("coordinator.log");

  sqlite3* other = nullptr;
  ASSERT_EQ(sqlite3_open_v2(database.c_str(), &other, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(other, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
  const auto locked = std::chrono::steady_clock::now();
  // Read through the locking connection itself (the harness's readers open read-write, and
  // would wait for this lock too).
  const auto experiment_row = [&] {
    std::string row;
    sqlite3_exec(
        other, "SELECT status || ' ' || results_done FROM experiments WHERE id = 1",
        [](void* out, int, char** values, char**) {
          *static_cast<std::string*>(out) = values[0] != nullptr ? values[0] : "";
          return 0;
        },
        &row, nullptr);
    return row;
  };
  const std::string before = experiment_row();
  setenv("CYCLONEDDS_URI", (std::string("file://") + BIKEOFC_TEST_DDS_CONFIG).c_str(), 1);
  protocol::DeploymentChoice choice;
  choice.domain = harness.domain();
  protocol::CoordinatorClient client(protocol::resolve_deployment(choice));
  ASSERT_TRUE(client.wait_for_coordinator(seconds(30)));
  // Status through the 15 s: asked every 250 ms, each answer timed.
  double slowest = 0;
  int answers = 0, answers_waiting = 0, unanswered = 0;
  std::string cli_status;
  while (std::chrono::steady_clock::now() - locked < seconds(15)) {
    const auto asked = std::chrono::steady_clock::now();
    protocol::Reply reply;
    try {
      reply = client.call(protocol::RequestKind::status, 0, "", seconds(5));
    } catch (const std::exception&) {  // no reply within 5 s
      ++unanswered;
      slowest = std::max(slowest, 5.0);
      continue;
    }
    slowest = std::max(
        slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count());
    ASSERT_EQ(reply.status, protocol::ReplyStatus::ok) << reply.message;
    ++answers;
    const auto database = nlohmann::json::parse(reply.text).at("database");
    if (database.at("waiting").get<bool>()) {
      ++answers_waiting;
      if (cli_status.empty() && database.at("waiting_seconds").get<double>() > 2) {
        cli_status =
            harness.run_cli({"status", "--domain", std::to_string(harness.domain())}).output;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  std::cout << answers << " status answers during the lock (" << answers_waiting
            << " saying the coordinator waits for the database), " << unanswered
            << " requests unanswered within 5 s, slowest " << slowest << " s\n";
  EXPECT_EQ(unanswered, 0);
  EXPECT_LT(slowest, 1.0);
  EXPECT_GE(answers_waiting, answers / 2) << "the wait begins at the first flush under the lock";
  EXPECT_NE(cli_status.find("waiting for the database for "), std::string::npos) << cli_status;
  EXPECT_EQ(experiment_row(), before) << "nothing was written under the lock";
  EXPECT_EQ(before.find("failed"), std::string::npos) << before;
  ASSERT_EQ(sqlite3_exec(other, "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(other);
  std::cout << "held the write lock for "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - locked).count()
            << " s\n";

  ASSERT_TRUE(wait_until([&] { return has_status(database, 1, "done"); }, seconds(60)))
      << harness.read_log("coordinator.log");
  EXPECT_EQ(stored_trials(database, 1), 200);
  const std::string log = harness.read_log("coordinator.log");
  EXPECT_NE(log.find("waiting for the database '"), std::string::npos) << log;
  EXPECT_NE(log.find("': locked by another process for "), std::string::npos) << log;
  EXPECT_NE(log.find("is free again after 1"), std::string::npos) << log;  // 14..15 s
  EXPECT_EQ(log.find("experiment 1 (busy) failed"), std::string::npos) << log;
  EXPECT_NE(log.find("experiment 1 (busy) done: 200 trials stored, 0 failed"), std::string::npos)
      << log;
}

}  // namespace
}  // namespace bikeofc::testing
