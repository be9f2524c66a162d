// Waiting out another process's write lock (database_waits.hpp): a write waits instead of
// failing, database_waits() says so meanwhile, and the waiting thread's hook runs between the
// back-off's tries, able to read through a connection of its own (the coordinator answers
// status that way while its loop waits). A hook is the setting thread's only.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <thread>

#include "bikeofc/storage/database_waits.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::make_trial;

/// A second connection holding the write lock, as a `sqlite3` shell in BEGIN IMMEDIATE would.
class ForeignLock {
 public:
  explicit ForeignLock(const std::string& path) {
    EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
  }
  ~ForeignLock() {
    release();
    sqlite3_close(db_);
  }
  void release() {
    if (held_) sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr);
    held_ = false;
  }

 private:
  sqlite3* db_ = nullptr;
  bool held_ = true;
};

TEST(DatabaseWait, AWriteWaitsOutAForeignLockWhileTheThreadsHookRunsAndReads) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "results.db").string();
  ResultStore store(path);
  const auto id = store.create_experiment(testing_support::speed_sweep(), "0.1.0");
  ResultStore reader(path, OpenMode::read_only);
  ForeignLock lock(path);
  int calls = 0;
  bool waiting_seen = false;
  std::size_t experiments_read = 0;
  set_database_wait_hook([&] {
    ++calls;
    waiting_seen = waiting_seen || database_waits().waiting;
    experiments_read = reader.experiments().size();  // a reader does not wait for the lock
    if (calls == 5) lock.release();
  });
  const auto waits_before = database_waits().waits;
  EXPECT_EQ(store.insert_trials(std::vector{make_trial(id, 0, 0)}), 1);
  set_database_wait_hook({});
  EXPECT_GE(calls, 5);
  EXPECT_TRUE(waiting_seen);
  EXPECT_EQ(experiments_read, 1u);
  EXPECT_EQ(database_waits().waits, waits_before + 1);
  EXPECT_FALSE(database_waits().waiting);
  EXPECT_EQ(store.experiment(id)->results_done, 1);
}

TEST(DatabaseWait, AnotherThreadsWaitDoesNotRunThisThreadsHook) {
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "results.db").string();
  ResultStore store(path);
  const auto id = store.create_experiment(testing_support::speed_sweep(), "0.1.0");
  int calls = 0;
  set_database_wait_hook([&] { ++calls; });
  {
    ForeignLock lock(path);
    std::thread writer([&] { store.insert_trials(std::vector{make_trial(id, 0, 0)}); });
    while (!database_waits().waiting) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a few tries of the back-off
    lock.release();
    writer.join();
  }
  set_database_wait_hook({});
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(store.experiment(id)->results_done, 1);
}

}  // namespace
}  // namespace bikeofc::storage
