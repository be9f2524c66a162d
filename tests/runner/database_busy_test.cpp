// A transient fault is waited out, not fatal (issue 28): another process holding a write
// transaction on the result database for 15 s (a `sqlite3` shell left open in BEGIN
// IMMEDIATE, here a real second SQLite connection) delays a running sweep, which then
// completes; nothing fails, and the coordinator's log says what it waited for.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <thread>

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
  std::this_thread::sleep_for(seconds(15));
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
