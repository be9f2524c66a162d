// A database of schema version 3 (made here from the frozen DDL of that version,
// results_v3.sql) is migrated to the current version when opened read-write, with every row
// intact, and read as it is when opened read-only. A newer file is refused, saying so.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <sstream>

#include "bikeofc/storage/result_store.hpp"
#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::query_text;

std::string read_fixture(const std::string& name) {
  std::ifstream in(std::string(BIKEOFC_STORAGE_FIXTURES) + "/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void execute(sqlite3* db, const std::string& sql) {
  char* message = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message), SQLITE_OK) << (message ? message : "");
}

// Two experiments of version 3, one done with two trials and a failed job, one running.
void make_version_3_database(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA journal_mode = WAL; PRAGMA foreign_keys = ON;");
  const std::string ddl = read_fixture("results_v3.sql");
  ASSERT_NE(ddl.find("PRAGMA user_version = 3;"), std::string::npos);
  execute(db, ddl);
  execute(db,
          "INSERT INTO experiments (id, name, status, spec_json, spec_hash, core_version, axes_json, seed, kind, "
          "trials_per_point, trials_total, trials_done, created_at, updated_at) VALUES "
          "(1, 'old', 'done', '{\"name\":\"old\"}', 'abc123', '0.1.0', '[\"speed_fraction\"]', -7, 'trials', 2, 4, "
          "2, '2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z'),"
          "(2, 'older', 'running', '{\"name\":\"older\"}', 'def456', '0.1.0', '[]', 5, 'stability', 1, 1, 0, "
          "'2026-01-02T00:00:00.000Z', '2026-01-02T00:00:00.000Z');"
          "INSERT INTO points (experiment_id, point, values_json, point_json, model, speed_fraction) VALUES "
          "(1, 0, '{\"speed_fraction\":0.9}', '{}', 'sdp', 0.9), (1, 1, '{\"speed_fraction\":1.1}', '{}', 'sdp', 1.1),"
          "(2, 0, '{}', '{}', 'bdp', NULL);"
          "INSERT INTO trials (experiment_id, point, trial, seed, skid, fell, skid_time, rms_cog_lean, max_curvature, "
          "max_steer_rate, rms_steer, rms_upper_lean, intervals, worker, run_seconds, core_version, build_flags, "
          "stored_at) VALUES "
          "(1, 0, 0, -1, 0, 0, NULL, 0.0123456789012345, 0.1, 1.5, 0.3, 0.2, 3000, 'w', 0.25, '0.1.0', 'GNU', 't'),"
          "(1, 1, 1, 42, 1, 0, 12.5, NULL, 0.2, 1.6, 0.3, 0.2, 1250, 'w', 0.5, '0.1.0', 'GNU', 't');"
          "INSERT INTO failed_jobs VALUES (1, 1, 0, 1, 'DARE has no solution', 't');");
  sqlite3_close(db);
}

class SchemaMigrationTest : public testing::Test {
 protected:
  testing_support::TemporaryDirectory directory_;
  std::string path_ = (directory_.path() / "v3.db").string();
};

TEST_F(SchemaMigrationTest, Version3FileIsMigratedWithEveryRowIntact) {
  make_version_3_database(path_);
  ResultStore store(path_);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM pragma_foreign_key_check"), "0");
  // Version 5: the copy of each resolved point is gone, the points themselves stay.
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM pragma_table_info('points') WHERE name = 'point_json'"), "0");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM points"), "3");
  // The rebuilt table's references are still to "experiments", not to the renamed old one.
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM sqlite_schema WHERE sql LIKE '%experiments_v3%'"), "0");

  const auto rows = store.experiments();
  ASSERT_EQ(rows.size(), 2u);
  const ExperimentRow& old = rows[0];
  EXPECT_EQ(old.id, 1);
  EXPECT_EQ(old.name, "old");
  EXPECT_EQ(old.status, ExperimentStatus::done);
  EXPECT_EQ(old.status_message, "");
  EXPECT_EQ(old.spec_json, "{\"name\":\"old\"}");
  EXPECT_EQ(old.spec_hash, "abc123");
  EXPECT_EQ(old.axes, std::vector<std::string>{"speed_fraction"});
  EXPECT_EQ(old.seed, static_cast<std::uint64_t>(-7));
  EXPECT_EQ(old.trials_per_point, 2);
  EXPECT_EQ(old.trials_total, 4);
  EXPECT_EQ(old.trials_done, 2);
  EXPECT_EQ(old.trials_failed, 1);
  EXPECT_EQ(old.created_at, "2026-01-01T00:00:00.000Z");
  EXPECT_EQ(old.updated_at, "2026-01-01T00:01:00.000Z");
  EXPECT_EQ(rows[1].status, ExperimentStatus::running);
  EXPECT_EQ(rows[1].kind, "stability");

  const auto trials = store.trials(1);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0].seed, ~std::uint64_t{0});
  EXPECT_EQ(trials[0].result.rms_cog_lean, 0.0123456789012345);
  EXPECT_EQ(trials[1].result.skid_time, 12.5);
  EXPECT_EQ(store.point_summaries(1).size(), 2u);

  // What version 4 adds works, and the foreign keys still cascade from experiments.
  store.set_status(2, ExperimentStatus::failed, "the disk holding x is full");
  EXPECT_EQ(store.experiment(2)->status_message, "the disk holding x is full");
  const auto id = store.create_experiment(testing_support::speed_sweep(), "0.1.0");
  EXPECT_EQ(id, 3);
  EXPECT_EQ(store.insert_trials(std::vector{testing_support::make_trial(id, 0, 0)}), 1);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA foreign_keys = ON; DELETE FROM experiments WHERE id = 1;");
  sqlite3_close(db);
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM points WHERE experiment_id = 1"), "0");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials WHERE experiment_id = 1"), "0");
}

TEST_F(SchemaMigrationTest, MigratedFileReopensWithoutMigratingAgain) {
  make_version_3_database(path_);
  { ResultStore store(path_); }
  ResultStore again(path_);
  EXPECT_EQ(again.experiments().size(), 2u);
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
}

TEST_F(SchemaMigrationTest, ReadOnlyOpenOfVersion3ReadsItWithoutMigrating) {
  make_version_3_database(path_);
  ResultStore reader(path_, OpenMode::read_only);
  const auto rows = reader.experiments();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].status, ExperimentStatus::done);
  EXPECT_EQ(rows[0].status_message, "");
  EXPECT_EQ(reader.trials(1).size(), 2u);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), "3");
}

TEST_F(SchemaMigrationTest, NewerFileIsRefusedSayingANewerBikeofcWroteIt) {
  { ResultStore store(path_); }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA user_version = " + std::to_string(kResultSchemaVersion + 1));
  sqlite3_close(db);
  for (const OpenMode mode : {OpenMode::read_write, OpenMode::read_only}) {
    try {
      ResultStore store(path_, mode);
      FAIL() << "no exception";
    } catch (const std::runtime_error& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("newer bikeofc"), std::string::npos) << message;
      EXPECT_NE(message.find(path_), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace bikeofc::storage
