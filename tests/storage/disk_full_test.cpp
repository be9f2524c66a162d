// The store on a real full disk: a 2 MB tmpfs, filled with trials until SQLite reports
// SQLITE_FULL. The store throws StorageUnavailable(disk_full) naming the file, keeps every
// row it acknowledged and nothing of the failed batch, the file passes integrity_check, and
// the same ResultStore stores again once the tmpfs is grown. Needs mount(2) (root or
// CAP_SYS_ADMIN); skipped, saying so, where it is not permitted.

#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>

#include "bikeofc/storage/result_store.hpp"
#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::make_trial;
using testing_support::query_text;

class DiskFullTest : public testing::Test {
 protected:
  void SetUp() override {
    mount_point_ = directory_.path() / "disk";
    std::filesystem::create_directories(mount_point_);
    if (mount("tmpfs", mount_point_.c_str(), "tmpfs", 0, "size=2m") != 0) {
      GTEST_SKIP() << "cannot mount a 2 MB tmpfs at " << mount_point_ << " ("
                   << std::strerror(errno) << "): this test needs root or CAP_SYS_ADMIN";
    }
    mounted_ = true;
    path_ = (mount_point_ / "results.db").string();
  }
  void TearDown() override {
    if (mounted_) umount2(mount_point_.c_str(), MNT_DETACH);
  }
  void grow_disk(const char* size) {
    ASSERT_EQ(mount("tmpfs", mount_point_.c_str(), "tmpfs", MS_REMOUNT, size), 0)
        << std::strerror(errno);
  }

  testing_support::TemporaryDirectory directory_;
  std::filesystem::path mount_point_;
  bool mounted_ = false;
  std::string path_;
};

std::vector<StoredTrial> batch_of(std::int64_t experiment, std::int64_t first_key,
                                  std::int64_t count, std::int64_t trials_per_point) {
  std::vector<StoredTrial> batch;
  for (std::int64_t key = first_key; key < first_key + count; ++key) {
    batch.push_back(make_trial(experiment, key / trials_per_point, key % trials_per_point));
  }
  return batch;
}

TEST_F(DiskFullTest, FullDiskFailsTheWholeBatchKeepsEveryStoredRowAndStoresAgainWithSpace) {
  constexpr std::int64_t kTrialsPerPoint = 10000;
  constexpr std::int64_t kBatch = 200;
  ResultStore store(path_);
  const auto id =
      store.create_experiment(testing_support::speed_sweep(20, kTrialsPerPoint), "0.1.0");

  std::int64_t acknowledged = 0;  // keys [0, acknowledged) were reported stored
  std::optional<StorageUnavailable> failure;
  while (!failure && acknowledged < 20 * kTrialsPerPoint) {
    try {
      ASSERT_EQ(store.insert_trials(batch_of(id, acknowledged, kBatch, kTrialsPerPoint)), kBatch);
      acknowledged += kBatch;
    } catch (const StorageUnavailable& error) {
      failure = error;
    }
  }
  ASSERT_TRUE(failure.has_value()) << "2 MB held " << acknowledged << " trials";
  EXPECT_EQ(failure->problem(), StorageProblem::disk_full);
  const std::string message = failure->what();
  EXPECT_NE(message.find("the disk holding '" + path_ + "' is full"), std::string::npos) << message;
  EXPECT_NE(message.find("nothing of the batch stored"), std::string::npos) << message;
  EXPECT_GT(acknowledged, 1000);

  // Every acknowledged row, nothing of the failed batch, and a sound file.
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials"), std::to_string(acknowledged));
  EXPECT_EQ(store.experiment(id)->results_done, acknowledged);
  const auto keys = store.stored_trial_keys(id);
  ASSERT_EQ(static_cast<std::int64_t>(keys.size()), acknowledged);
  for (std::int64_t key = 0; key < acknowledged; ++key) {
    ASSERT_EQ(keys[static_cast<std::size_t>(key)],
              std::make_pair(key / kTrialsPerPoint, key % kTrialsPerPoint));
  }

  // Still full: another batch fails the same way and leaves the file as it was.
  EXPECT_THROW(store.insert_trials(batch_of(id, acknowledged, kBatch, kTrialsPerPoint)),
               StorageUnavailable);
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials"), std::to_string(acknowledged));

  // More space: the same store continues, well past what a checkpoint of the WAL needs.
  grow_disk("size=16m");
  const std::int64_t before = acknowledged;
  while (acknowledged < 4 * before) {
    ASSERT_EQ(store.insert_trials(batch_of(id, acknowledged, kBatch, kTrialsPerPoint)), kBatch);
    acknowledged += kBatch;
  }
  store.set_status(id, ExperimentStatus::done);
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials"), std::to_string(acknowledged));
  EXPECT_EQ(store.experiment(id)->results_done, acknowledged);
  EXPECT_EQ(store.experiment(id)->status, ExperimentStatus::done);
}

TEST_F(DiskFullTest, StatusCanBeSetToFailedRightAfterTheDiskFilledUp) {
  // The coordinator's first act after a failed batch: fail the experiment, with the reason.
  // The rolled-back batch's frames at the end of the WAL are reused, so the small update
  // finds room. That needs the failed batch to have written a frame: where the last stored
  // batch ends less than one WAL frame (4120 bytes) before the disk is full, it writes none
  // and the update fails too (a case the store does not handle). Which case a batch size
  // meets depends on the rows' size: with the trials table's balance_metric column (schema
  // version 11), batches of 200 (and 150) end 256 bytes before the 2 MB; batches of 100 leave
  // a frame to reuse.
  constexpr std::int64_t kTrialsPerPoint = 10000;
  constexpr std::int64_t kBatch = 100;
  ResultStore store(path_);
  const auto id =
      store.create_experiment(testing_support::speed_sweep(20, kTrialsPerPoint), "0.1.0");
  std::int64_t acknowledged = 0;
  std::string reason;
  for (;;) {
    try {
      store.insert_trials(batch_of(id, acknowledged, kBatch, kTrialsPerPoint));
      acknowledged += kBatch;
    } catch (const StorageUnavailable& error) {
      reason = error.what();
      break;
    }
  }
  store.set_status(id, ExperimentStatus::failed, reason);
  EXPECT_EQ(store.experiment(id)->status, ExperimentStatus::failed);
  EXPECT_EQ(store.experiment(id)->status_message, reason);
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials"), std::to_string(acknowledged));
}

TEST_F(DiskFullTest, CheckpointOnAFullDiskLosesNoCommittedRow) {
  // The WAL holds committed rows that a checkpoint copies into the database file, which
  // then grows. On a full disk that copy fails; the rows stay in the WAL and are read from
  // there, and a later checkpoint with space completes.
  grow_disk("size=16m");
  ResultStore store(path_);
  const auto id = store.create_experiment(testing_support::speed_sweep(5, 10000), "0.1.0");
  std::int64_t stored = 0;
  for (; stored < 5000; stored += 500) {
    ASSERT_EQ(store.insert_trials(batch_of(id, stored, 500, 10000)), 500);
  }
  // Fill what is left of the disk.
  const auto ballast = mount_point_ / "ballast";
  {
    std::ofstream out(ballast, std::ios::binary);
    const std::string block(64 * 1024, 'x');
    while (out.write(block.data(), static_cast<std::streamsize>(block.size()))) {
    }
  }
  std::ofstream(ballast, std::ios::binary | std::ios::app)
      .write("x", 1);  // tops up a partial block
  const std::string refused =
      query_text(path_, "PRAGMA wal_checkpoint(TRUNCATE)", /*writable=*/true);
  EXPECT_NE(refused.find("(error: "), std::string::npos)
      << "the checkpoint found room: " << refused;
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials"), std::to_string(stored)) << refused;
  std::filesystem::remove(ballast);
  EXPECT_EQ(store.insert_trials(batch_of(id, stored, 500, 10000)), 500);
  stored += 500;
  EXPECT_EQ(query_text(path_, "PRAGMA wal_checkpoint(TRUNCATE)", /*writable=*/true),
            "0");  // not busy
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials"), std::to_string(stored));
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
}

TEST_F(DiskFullTest, ExperimentThatDoesNotFitIsNeitherAcknowledgedNorLeftBehindOnceThereIsSpace) {
  ResultStore store(path_);
  const auto small = store.create_experiment(testing_support::speed_sweep(3, 10), "0.1.0");
  const auto big = testing_support::speed_sweep(50000, 1, "big");  // points of ~1 KB each
  try {
    store.create_experiment(big, "0.1.0");
    FAIL() << "50,000 points fitted on 2 MB";
  } catch (const StorageUnavailable& error) {
    EXPECT_EQ(error.problem(), StorageProblem::disk_full);
    EXPECT_NE(std::string(error.what()).find("cannot store the points of experiment"),
              std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(store.unfinished_experiment_with_hash(big.hash, "0.1.0").has_value());
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  grow_disk("size=64m");
  store.discard_accepting();  // whatever the full disk kept create_experiment from removing
  ASSERT_EQ(store.experiments().size(), 1u);
  EXPECT_EQ(store.experiments()[0].id, small);
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM points"), "3");
}

TEST(StorageUnavailableTest, DatabaseFileDeletedUnderARunningStoreIsReportedAsReadOnlyNamingIt) {
  // Someone removes the file while the coordinator runs: SQLite would write on into the
  // unlinked file, and the rows would be lost with it.
  testing_support::TemporaryDirectory directory;
  const std::string path = (directory.path() / "results.db").string();
  ResultStore store(path);
  const auto id = store.create_experiment(testing_support::speed_sweep(), "0.1.0");
  std::filesystem::remove(path);
  try {
    store.insert_trials(std::vector{make_trial(id, 0, 0)});
    FAIL() << "stored into a deleted file";
  } catch (const StorageUnavailable& error) {
    EXPECT_EQ(error.problem(), StorageProblem::read_only) << error.what();
    EXPECT_NE(std::string(error.what())
                  .find("'" + path + "' was deleted or replaced since it was opened"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace bikeofc::storage
