// Every write path of the store on a real full disk (issue 28): a 16 MB tmpfs holding a
// database with an experiment of each kind and rows of every table, its WAL checkpointed
// away and the rest of the disk filled by a ballast file, so that any write needs a block
// the disk does not have. For each write (acceptance, trial and stability rows, threshold and
// boundary rows, a failed job, a status change, the crash-loop counter, discarding what a
// crash left accepting) the same four things hold: the fault is reported (StorageUnavailable
// disk_full naming the file), nothing stored is lost and no row is added or changed (every
// table compared whole, integrity_check ok), and once the ballast is gone the same store
// makes the same write. Start-up: a store opens on the full disk and reads everything.
// Needs mount(2) (root or CAP_SYS_ADMIN); skipped, saying so, where it is not permitted.

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>

#include "bikeofc/storage/result_store.hpp"
#include "storage_test_support.hpp"
#include "stored_thresholds.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::make_trial;
using testing_support::query_text;

/// Every row of every table, in rowid order, as the sqlite3 shell's quote() writes values:
/// what "nothing lost, nothing added" is compared on.
std::string every_row(const std::string& path) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  std::vector<std::string> tables;
  sqlite3_exec(
      db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name",
      [](void* out, int, char** values, char**) {
        static_cast<std::vector<std::string>*>(out)->push_back(values[0]);
        return 0;
      },
      &tables, nullptr);
  std::string text;
  for (const std::string& table : tables) {
    text += "-- " + table + "\n";
    sqlite3_stmt* statement = nullptr;
    const std::string sql = "SELECT * FROM \"" + table + "\"";
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
      text += std::string("(error: ") + sqlite3_errmsg(db) + ")\n";
      continue;
    }
    while (sqlite3_step(statement) == SQLITE_ROW) {
      for (int column = 0; column < sqlite3_column_count(statement); ++column) {
        const auto* value = sqlite3_column_text(statement, column);
        text += value != nullptr ? reinterpret_cast<const char*>(value) : "NULL";
        text += '|';
      }
      text += '\n';
    }
    sqlite3_finalize(statement);
  }
  sqlite3_close(db);
  return text;
}

StoredStability analysis(std::int64_t experiment, std::int64_t point) {
  StoredStability row;
  row.experiment_id = experiment;
  row.point = point;
  row.stability.sampled.spectral_radius = 0.5 + 0.01 * static_cast<double>(point);
  row.stability.sampled.control_interval = 0.01;
  row.stability.sampled.dimension = 8;
  row.core_version = "0.1.0";
  return row;
}

StoredThreshold threshold(std::int64_t experiment, std::int64_t grid_point, double estimate) {
  StoredThreshold row;
  row.experiment_id = experiment;
  row.grid_point = grid_point;
  row.edge = "lower";
  row.values = {{"noise", 0.01 * static_cast<double>(grid_point + 1)}};
  row.status = "running";
  row.estimate = estimate;
  row.interval_low = estimate - 0.01;
  row.interval_high = estimate + 0.01;
  row.credibility = 0.95;
  row.trials = 16;
  row.skids = 5;
  row.rounds = 2;
  return row;
}

StoredBoundary boundary(std::int64_t experiment, std::int64_t grid_point, std::string status) {
  StoredBoundary row;
  row.experiment_id = experiment;
  row.grid_point = grid_point;
  row.values = {{"tau3", grid_point == 0 ? 0.2 : 0.3}};
  row.status = std::move(status);
  row.level = 1;
  row.evaluations = 9;
  row.lattice_points = 5;
  row.stable_fraction = 0.5;
  row.polylines = {{{1.0, 2.0}, {3.0, 4.0}}};
  return row;
}

/// The experiments of the prepared database.
struct Stored {
  std::int64_t sweep = 0, window = 0, plane = 0, accepting = 0;
};

/// One write path: the write, and what it leaves once it has worked.
struct WritePath {
  std::string name;
  std::function<void(ResultStore&, const Stored&)> write;
  std::function<void(ResultStore&, const Stored&)> check_written;
};

std::ostream& operator<<(std::ostream& out, const WritePath& path) { return out << path.name; }

std::vector<WritePath> write_paths() {
  return {
      {"acceptance",
       [](ResultStore& store, const Stored&) {
         store.create_experiment(testing_support::speed_sweep(4, 10, "late"), "0.1.0");
       },
       [](ResultStore& store, const Stored&) {
         const auto rows = store.experiments();
         ASSERT_EQ(rows.size(), 5u);
         EXPECT_EQ(rows.back().name, "late");
         EXPECT_EQ(rows.back().status, ExperimentStatus::queued);
       }},
      {"trial_rows",
       [](ResultStore& store, const Stored& ids) {
         std::vector<StoredTrial> batch;
         for (int trial = 0; trial < 10; ++trial) batch.push_back(make_trial(ids.sweep, 1, trial));
         EXPECT_EQ(store.insert_trials(batch), 10);
       },
       [](ResultStore& store, const Stored& ids) {
         EXPECT_EQ(store.experiment(ids.sweep)->results_done, 20);
         EXPECT_EQ(store.trials(ids.sweep, 1).size(), 10u);
       }},
      {"stability_rows",
       [](ResultStore& store, const Stored& ids) {
         EXPECT_EQ(store.insert_stability(std::vector{analysis(ids.plane, 7)}), 1);
       },
       [](ResultStore& store, const Stored& ids) {
         EXPECT_EQ(store.stored_analyses(ids.plane).size(), 2u);
         EXPECT_EQ(store.experiment(ids.plane)->results_done, 2);
       }},
      {"threshold_rows",
       [](ResultStore& store, const Stored& ids) {
         store.store_thresholds(
             std::vector{threshold(ids.window, 0, 0.97), threshold(ids.window, 1, 0.93)});
       },
       [](ResultStore& store, const Stored& ids) {
         const auto rows = store.thresholds(ids.window);
         ASSERT_EQ(rows.size(), 2u);
         EXPECT_EQ(rows[0].estimate, 0.97);  // replaced
         EXPECT_EQ(rows[1].estimate, 0.93);  // added
       }},
      {"boundary_rows",
       [](ResultStore& store, const Stored& ids) {
         store.store_boundaries(std::vector{boundary(ids.plane, 0, "done")});
       },
       [](ResultStore& store, const Stored& ids) {
         const auto rows = store.boundaries(ids.plane);
         ASSERT_EQ(rows.size(), 1u);
         EXPECT_EQ(rows[0].status, "done");
       }},
      {"failed_jobs",
       [](ResultStore& store, const Stored& ids) {
         store.record_failed_job(ids.sweep, 1, 0, 10, "worker crashed");
       },
       [](ResultStore& store, const Stored& ids) {
         const auto failed = store.failed_jobs(ids.sweep);
         ASSERT_EQ(failed.size(), 2u);
         EXPECT_EQ(failed[0].error, "worker crashed");  // by point
         EXPECT_EQ(store.experiment(ids.sweep)->results_failed, 20);
       }},
      {"status_changes",
       [](ResultStore& store, const Stored& ids) {
         store.set_status(ids.sweep, ExperimentStatus::failed, "the disk is full");
       },
       [](ResultStore& store, const Stored& ids) {
         EXPECT_EQ(store.experiment(ids.sweep)->status, ExperimentStatus::failed);
         EXPECT_EQ(store.experiment(ids.sweep)->status_message, "the disk is full");
       }},
      {"resume_attempts",
       [](ResultStore& store, const Stored& ids) {
         EXPECT_EQ(store.count_resume_attempt(ids.window), 2);
       },
       [](ResultStore& store, const Stored& ids) {
         store.clear_resume_attempts(ids.window);
         EXPECT_EQ(store.count_resume_attempt(ids.window), 1);
       }},
      {"discarding_an_interrupted_acceptance",
       [](ResultStore& store, const Stored&) { EXPECT_EQ(store.discard_accepting(), 1); },
       [](ResultStore& store, const Stored& ids) {
         EXPECT_FALSE(store.experiment(ids.accepting).has_value());
         EXPECT_EQ(store.experiments().size(), 3u);
       }},
  };
}

/// The prepared database on its tmpfs.
class FullDiskDatabase : public ::testing::Test {
 protected:
  void SetUp() override {
    mount_point_ = directory_.path() / "disk";
    std::filesystem::create_directories(mount_point_);
    if (mount("tmpfs", mount_point_.c_str(), "tmpfs", 0, "size=16m") != 0) {
      GTEST_SKIP() << "cannot mount a 16 MB tmpfs at " << mount_point_ << " ("
                   << std::strerror(errno) << "): this test needs root or CAP_SYS_ADMIN";
    }
    mounted_ = true;
    path_ = (mount_point_ / "results.db").string();
    ResultStore store(path_);
    ids_.sweep = store.create_experiment(testing_support::speed_sweep(3, 10), "0.1.0");
    ids_.window = store.create_experiment(speed_window_spec(30), "0.1.0");
    ids_.plane = store.create_experiment(testing_support::boundary_plane_spec(), "0.1.0");
    std::vector<StoredTrial> trials;
    for (int trial = 0; trial < 10; ++trial) trials.push_back(make_trial(ids_.sweep, 0, trial));
    store.insert_trials(trials);
    store.insert_stability(std::vector{analysis(ids_.plane, 4)});
    store.store_thresholds(std::vector{threshold(ids_.window, 0, 0.95)});
    store.store_boundaries(std::vector{boundary(ids_.plane, 0, "tracing")});
    store.record_failed_job(ids_.sweep, 2, 0, 10, "deadline");
    store.set_status(ids_.sweep, ExperimentStatus::running);
    store.count_resume_attempt(ids_.window);
    ids_.accepting = store.create_experiment(testing_support::speed_sweep(2, 5, "cut"), "0.1.0");
    ASSERT_EQ(query_text(path_,
                         "UPDATE experiments SET status = 'accepting' WHERE id = " +
                             std::to_string(ids_.accepting) + " RETURNING id",
                         /*writable=*/true),
              std::to_string(ids_.accepting));
  }
  void TearDown() override {
    if (mounted_) umount2(mount_point_.c_str(), MNT_DETACH);
  }

  /// Checkpoints the WAL away (so that a write must grow it) and fills the disk to its last
  /// byte.
  void fill_disk() {
    checkpoint();
    fill_ballast();
  }
  void checkpoint() {
    ASSERT_EQ(query_text(path_, "PRAGMA wal_checkpoint(TRUNCATE)", /*writable=*/true), "0");
  }
  void fill_ballast() {
    std::ofstream out(ballast(), std::ios::binary);
    const std::string block(64 * 1024, 'x');
    while (out.write(block.data(), static_cast<std::streamsize>(block.size()))) {
    }
    out.close();
    for (int i = 0; i < 64; ++i)  // top up a partial block, byte by byte
      std::ofstream(ballast(), std::ios::binary | std::ios::app).write("x", 1);
  }
  std::filesystem::path ballast() const { return mount_point_ / "ballast"; }

  testing_support::TemporaryDirectory directory_;
  std::filesystem::path mount_point_;
  bool mounted_ = false;
  std::string path_;
  Stored ids_;
};

class DiskFullMatrix : public FullDiskDatabase, public ::testing::WithParamInterface<WritePath> {};

TEST_P(DiskFullMatrix, TheFaultIsReportedNothingIsLostOrAddedAndTheWriteWorksWithSpace) {
  const WritePath& path = GetParam();
  ResultStore store(path_);
  const std::string before = every_row(path_);
  fill_disk();

  // Reported: the disk named, its kind.
  try {
    path.write(store, ids_);
    FAIL() << path.name << " found room on a full disk";
  } catch (const StorageUnavailable& error) {
    EXPECT_EQ(error.problem(), StorageProblem::disk_full) << error.what();
    EXPECT_NE(std::string(error.what()).find("the disk holding '" + path_ + "' is full"),
              std::string::npos)
        << error.what();
  }
  // Nothing lost, nothing added or changed, a sound file; the same again while still full.
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(every_row(path_), before);
  EXPECT_THROW(path.write(store, ids_), StorageUnavailable);
  EXPECT_EQ(every_row(path_), before);

  // Space again: the same store makes the write.
  std::filesystem::remove(ballast());
  path.write(store, ids_);
  path.check_written(store, ids_);
  EXPECT_NE(every_row(path_), before);
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
}

INSTANTIATE_TEST_SUITE_P(EveryWritePath, DiskFullMatrix, ::testing::ValuesIn(write_paths()),
                         [](const auto& info) { return info.param.name; });

// Start-up: a store opens read-write on the full disk (the coordinator's first act) and
// reads everything; what a start writes (discarding, the crash-loop count) is above. The
// store's connections leave the -wal and -shm files when the last one closes (persistent
// WAL): creating them needs space, and opening failed with a disk I/O error before.
TEST_F(FullDiskDatabase, AStoreOpensOnTheFullDiskAndReadsEverything) {
  const std::string before = every_row(path_);
  {
    // The coordinator stops, the last to close the file; then the disk fills.
    ResultStore running(path_);
    checkpoint();
  }
  fill_ballast();
  ResultStore store(path_);
  EXPECT_EQ(store.experiments().size(), 4u);
  EXPECT_EQ(store.trials(ids_.sweep).size(), 10u);
  EXPECT_EQ(store.thresholds(ids_.window).size(), 1u);
  EXPECT_EQ(store.boundaries(ids_.plane).size(), 1u);
  EXPECT_EQ(store.failed_jobs(ids_.sweep).size(), 1u);
  EXPECT_EQ(every_row(path_), before);
}

}  // namespace
}  // namespace bikeofc::storage
