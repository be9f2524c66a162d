// DatabaseLock: one holder per database file, a second one refused naming the holder's host
// and pid, and the lock gone with its holder, however that dies.

#include "bikeofc/storage/database_lock.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <memory>

#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

class DatabaseLockTest : public testing::Test {
 protected:
  testing_support::TemporaryDirectory directory_;
  std::string path_ = (directory_.path() / "results.db").string();
};

std::string host_name() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

// A child process that takes the lock, writes "locked" to a pipe, and waits for SIGKILL.
pid_t start_holder(const std::string& path) {
  int ready[2];
  if (pipe(ready) != 0) return -1;
  const pid_t child = fork();
  if (child == 0) {
    close(ready[0]);
    try {
      DatabaseLock lock(path);
      [[maybe_unused]] auto n = write(ready[1], "L", 1);
      for (;;) pause();
    } catch (...) {
      _exit(3);
    }
  }
  close(ready[1]);
  char byte = 0;
  const bool locked = read(ready[0], &byte, 1) == 1;
  close(ready[0]);
  if (!locked) {
    waitpid(child, nullptr, 0);
    return -1;
  }
  return child;
}

void kill_and_reap(pid_t child) {
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
}

TEST_F(DatabaseLockTest, SecondProcessIsRefusedNamingTheHoldersHostAndPid) {
  const pid_t holder = start_holder(path_);
  ASSERT_GT(holder, 0);
  try {
    DatabaseLock second(path_);
    kill_and_reap(holder);
    FAIL() << "the second lock was granted";
  } catch (const DatabaseInUse& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("database " + path_ + " is in use by the coordinator on host " +
                           host_name() + ", pid " + std::to_string(holder) + " since 20"),
              std::string::npos)
        << message;
    EXPECT_EQ(error.holder().pid, std::to_string(holder));
  }
  kill_and_reap(holder);
}

TEST_F(DatabaseLockTest, LockIsFreeOnceItsHolderIsKilled) {
  const pid_t holder = start_holder(path_);
  ASSERT_GT(holder, 0);
  EXPECT_THROW(DatabaseLock refused(path_), DatabaseInUse);
  kill_and_reap(holder);
  DatabaseLock mine(path_);  // would throw if the dead process still held it
  std::ifstream record(DatabaseLock::lock_path_for(path_));
  std::string text((std::istreambuf_iterator<char>(record)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("pid " + std::to_string(getpid()) + "\n"), std::string::npos) << text;
}

TEST_F(DatabaseLockTest, SecondLockInTheSameProcessIsRefusedAndTheFirstReleasesOnDestruction) {
  {
    DatabaseLock first(path_);
    EXPECT_THROW(DatabaseLock second(path_), DatabaseInUse);
  }
  DatabaseLock again(path_);
  EXPECT_EQ(again.lock_path(), path_ + "-coordinator.lock");
}

TEST_F(DatabaseLockTest, ProcessStartedByTheHolderDoesNotKeepTheLockAfterTheHolderLetsGo) {
  // A worker started with fork and exec, still running when the coordinator ends: had it
  // inherited the lock's descriptor, it would hold the lock on.
  auto lock = std::make_unique<DatabaseLock>(path_);
  int exec_done[2];  // close-on-exec: its write end closes when the worker has exec'd
  ASSERT_EQ(pipe2(exec_done, O_CLOEXEC), 0);
  const pid_t worker = fork();
  ASSERT_GE(worker, 0);
  if (worker == 0) {
    execl("/bin/sleep", "sleep", "30", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(exec_done[1]);
  char byte = 0;
  ASSERT_EQ(read(exec_done[0], &byte, 1), 0);  // end of file: the worker runs sleep now
  close(exec_done[0]);
  lock.reset();
  EXPECT_NO_THROW(DatabaseLock next(path_));
  kill_and_reap(worker);
}

TEST_F(DatabaseLockTest, LockOfNoFileIsAUsageError) {
  EXPECT_THROW(DatabaseLock lock(""), std::invalid_argument);
  EXPECT_THROW(DatabaseLock lock(":memory:"), std::invalid_argument);
}

}  // namespace
}  // namespace bikeofc::storage
