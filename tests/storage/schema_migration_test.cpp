// Databases of schema versions 3, 5, 6, 7, 8, 9 and 10 (made here from the frozen DDL of those
// versions, results_v3.sql, results_v5.sql, ..., results_v10.sql) are migrated to the
// current version when opened read-write, with every row intact, and read as they are when opened
// read-only. A newer file is opened when its compatible version is not newer than this build's, and
// refused, saying so, when it is.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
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
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message), SQLITE_OK)
      << (message ? message : "");
}

// Two experiments of version 3, one done with two trials and a failed job, one running.
void make_version_3_database(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA journal_mode = WAL; PRAGMA foreign_keys = ON;");
  const std::string ddl = read_fixture("results_v3.sql");
  ASSERT_NE(ddl.find("PRAGMA user_version = 3;"), std::string::npos);
  execute(db, ddl);
  execute(
      db,
      "INSERT INTO experiments (id, name, status, spec_json, spec_hash, core_version, axes_json, "
      "seed, kind, "
      "trials_per_point, trials_total, trials_done, created_at, updated_at) VALUES "
      "(1, 'old', 'done', '{\"name\":\"old\"}', 'abc123', '0.1.0', '[\"speed_fraction\"]', -7, "
      "'trials', 2, 4, "
      "2, '2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z'),"
      "(2, 'older', 'running', '{\"name\":\"older\"}', 'def456', '0.1.0', '[]', 5, 'stability', 1, "
      "1, 0, "
      "'2026-01-02T00:00:00.000Z', '2026-01-02T00:00:00.000Z');"
      "INSERT INTO points (experiment_id, point, values_json, point_json, model, speed_fraction) "
      "VALUES "
      "(1, 0, '{\"speed_fraction\":0.9}', '{}', 'sdp', 0.9), (1, 1, '{\"speed_fraction\":1.1}', "
      "'{}', 'sdp', 1.1),"
      "(2, 0, '{}', '{}', 'bdp', NULL);"
      "INSERT INTO trials (experiment_id, point, trial, seed, skid, fell, skid_time, rms_cog_lean, "
      "max_curvature, "
      "max_steer_rate, rms_steer, rms_upper_lean, intervals, worker, run_seconds, core_version, "
      "build_flags, "
      "stored_at) VALUES "
      "(1, 0, 0, -1, 0, 0, NULL, 0.0123456789012345, 0.1, 1.5, 0.3, 0.2, 3000, 'w', 0.25, '0.1.0', "
      "'GNU', 't'),"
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
  EXPECT_EQ(
      query_text(path_,
                 "SELECT COUNT(*) FROM pragma_table_info('points') WHERE name = 'point_json'"),
      "0");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM points"), "3");
  // The rebuilt table's references are still to "experiments", not to the renamed old one.
  EXPECT_EQ(
      query_text(path_, "SELECT COUNT(*) FROM sqlite_schema WHERE sql LIKE '%experiments_old%'"),
      "0");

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
  EXPECT_EQ(old.computation, spec::Computation{spec::TrialsComputation{2}});
  EXPECT_EQ(old.results_total, 4);
  EXPECT_EQ(old.results_done, 2);
  EXPECT_EQ(old.results_failed, 1);
  EXPECT_EQ(old.created_at, "2026-01-01T00:00:00.000Z");
  EXPECT_EQ(old.updated_at, "2026-01-01T00:01:00.000Z");
  EXPECT_EQ(rows[1].status, ExperimentStatus::running);
  // Its "1 trial per point" became no trials at all.
  EXPECT_EQ(rows[1].computation, spec::Computation{spec::StabilityComputation{}});
  EXPECT_EQ(query_text(path_, "SELECT quote(trials_per_point) FROM experiments WHERE id = 2"),
            "NULL");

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

// Stamps a current file as a newer version, readable by builds of `compatible` or later.
void stamp_newer(const std::string& path, std::int64_t compatible) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA user_version = " + std::to_string(kResultSchemaVersion + 1) +
                  "; UPDATE schema_meta SET value = " + std::to_string(compatible) +
                  " WHERE key = 'compatible_version'");
  sqlite3_close(db);
}

TEST_F(SchemaMigrationTest, NewFileRecordsItsVersionAndCompatibleVersion) {
  { ResultStore store(path_); }
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "SELECT value FROM schema_meta WHERE key = 'compatible_version'"),
            std::to_string(kResultSchemaVersion));
}

TEST_F(SchemaMigrationTest, NewerCompatibleFileIsOpenedAsItIsInBothModes) {
  std::int64_t id = 0;
  {
    ResultStore store(path_);
    id = store.create_experiment(testing_support::speed_sweep(), "0.1.0");
    store.insert_trials(std::vector{testing_support::make_trial(id, 0, 0)});
  }
  stamp_newer(path_, kResultSchemaVersion);
  {
    ResultStore writer(path_);
    EXPECT_EQ(writer.trials(id).size(), 1u);
    EXPECT_EQ(writer.insert_trials(std::vector{testing_support::make_trial(id, 0, 1)}), 1);
    EXPECT_EQ(writer.experiment(id)->results_done, 2);
  }
  ResultStore reader(path_, OpenMode::read_only);
  EXPECT_EQ(reader.trials(id).size(), 2u);
  EXPECT_EQ(reader.point_summaries(id).at(0).trials, 2);
  // Never migrated back, nor its compatible version rewritten.
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion + 1));
  EXPECT_EQ(query_text(path_, "SELECT value FROM schema_meta WHERE key = 'compatible_version'"),
            std::to_string(kResultSchemaVersion));
}

TEST_F(SchemaMigrationTest, NewerIncompatibleFileIsRefusedSayingANewerBikeofcWroteIt) {
  { ResultStore store(path_); }
  stamp_newer(path_, kResultSchemaVersion + 1);
  for (const OpenMode mode : {OpenMode::read_write, OpenMode::read_only}) {
    try {
      ResultStore store(path_, mode);
      FAIL() << "no exception";
    } catch (const std::runtime_error& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("newer bikeofc"), std::string::npos) << message;
      EXPECT_NE(
          message.find("schema version " + std::to_string(kResultSchemaVersion + 1) + " or later"),
          std::string::npos)
          << message;
      EXPECT_NE(message.find(path_), std::string::npos) << message;
    }
  }
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion + 1));
}

TEST_F(SchemaMigrationTest, FileOlderThanAnyMigratedVersionIsRefused) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  execute(db, "CREATE TABLE experiments (id INTEGER PRIMARY KEY); PRAGMA user_version = 2;");
  sqlite3_close(db);
  try {
    ResultStore store(path_);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(
        std::string(error.what()).find("has schema version 2, older than any this build reads"),
        std::string::npos)
        << error.what();
  }
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), "2");
}

// One experiment of version 5 with 10 trials at point 0, none of them skids (its Wilson
// interval starts at 0 %), and 10 at point 1, all of them skids.
void make_version_5_database(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA journal_mode = WAL; PRAGMA foreign_keys = ON;");
  const std::string ddl = read_fixture("results_v5.sql");
  ASSERT_NE(ddl.find("PRAGMA user_version = 5;"), std::string::npos);
  execute(db, ddl);
  std::string sql =
      "INSERT INTO experiments (id, name, status, spec_json, spec_hash, core_version, axes_json, "
      "seed, kind, "
      "trials_per_point, trials_total, trials_done, created_at, updated_at) VALUES "
      "(1, 'five', 'done', '{}', 'abc', '0.2.0', '[\"speed_fraction\"]', 3, 'trials', 10, 20, 20, "
      "'2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z');"
      "INSERT INTO points (experiment_id, point, values_json, model, speed_fraction) VALUES "
      "(1, 0, '{\"speed_fraction\":0.9}', 'sdp', 0.9), (1, 1, '{\"speed_fraction\":1.1}', 'sdp', "
      "1.1);";
  for (int point = 0; point < 2; ++point) {
    for (int trial = 0; trial < 10; ++trial) {
      sql += "INSERT INTO trials VALUES (1, " + std::to_string(point) + ", " +
             std::to_string(trial) + ", " + std::to_string(trial) + ", " + std::to_string(point) +
             ", 0, " + (point == 1 ? "3.5" : "NULL") +
             ", 0.01, 0.1, 1.5, 0.3, 0.2, 3000, 'w', 0.25, '0.2.0', 'GNU', 't');";
    }
  }
  execute(db, sql);
  sqlite3_close(db);
}

TEST_F(SchemaMigrationTest, Version5FileIsMigratedWithEveryRowIntact) {
  make_version_5_database(path_);
  const std::string trials_before =
      query_text(path_, "SELECT group_concat(quote(skid_time)) FROM trials");
  ResultStore store(path_);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "SELECT value FROM schema_meta WHERE key = 'compatible_version'"),
            std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "SELECT group_concat(quote(skid_time)) FROM trials"), trials_before);
  EXPECT_EQ(store.experiment(1)->results_done, 20);
  const auto summaries = store.point_summaries(1);
  ASSERT_EQ(summaries.size(), 2u);
  // The recreated view clamps the interval's ends.
  EXPECT_EQ(summaries[0].skid_ci_low, 0.0);
  EXPECT_LE(summaries[1].skid_ci_high, 100.0);
  EXPECT_EQ(query_text(path_, "SELECT skid_ci_low FROM point_summary WHERE point = 0"), "0.0");
  EXPECT_EQ(summaries[1].skids, 10);
}

TEST_F(SchemaMigrationTest, ReadOnlyOpenOfVersion5ReadsItWithoutMigrating) {
  make_version_5_database(path_);
  ResultStore reader(path_, OpenMode::read_only);
  EXPECT_EQ(reader.trials(1).size(), 20u);
  EXPECT_EQ(reader.point_summaries(1).at(1).skids, 10);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), "5");
}

// Version 6: a trials experiment (2 points x 2 trials, 3 stored) and a stability experiment
// of 2 points, one analysed, stored as "1 trial per point" with trials_done 1.
void make_version_6_database(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA journal_mode = WAL; PRAGMA foreign_keys = ON;");
  const std::string ddl = read_fixture("results_v6.sql");
  ASSERT_NE(ddl.find("PRAGMA user_version = 6;"), std::string::npos);
  execute(db, ddl);
  std::string sql =
      "INSERT INTO experiments (id, name, status, status_message, spec_json, spec_hash, "
      "core_version, axes_json, seed, kind, trials_per_point, trials_total, trials_done, "
      "created_at, updated_at) VALUES "
      "(1, 'trials', 'running', '', '{}', 'abc', '0.3.0', '[\"speed_fraction\"]', 3, 'trials', "
      "2, 4, 3, '2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z'),"
      "(2, 'map', 'failed', 'disk full', '{}', 'def', '0.3.0', '[\"kb2\"]', 1, 'stability', 1, "
      "2, 1, '2026-01-02T00:00:00.000Z', '2026-01-02T00:01:00.000Z');"
      "INSERT INTO points (experiment_id, point, values_json, model, speed_fraction) VALUES "
      "(1, 0, '{\"speed_fraction\":0.9}', 'sdp', 0.9), (1, 1, '{\"speed_fraction\":1.1}', "
      "'sdp', 1.1);"
      "INSERT INTO points (experiment_id, point, values_json, model, kb2) VALUES "
      "(2, 0, '{\"kb2\":1.0}', 'sdp', 1.0), (2, 1, '{\"kb2\":3.0}', 'sdp', 3.0);"
      "INSERT INTO stability (experiment_id, point, spectral_radius, stable, dimension, "
      "control_interval, worker, run_seconds, core_version, build_flags, stored_at) VALUES "
      "(2, 1, 0.75, 1, 84, 0.01, 'w', 0.002, '0.3.0', 'GNU', 't');"
      "INSERT INTO failed_jobs VALUES (1, 1, 1, 1, 'boom', 't');";
  for (const auto& [point, trial] : {std::pair{0, 0}, std::pair{0, 1}, std::pair{1, 0}}) {
    sql += "INSERT INTO trials VALUES (1, " + std::to_string(point) + ", " + std::to_string(trial) +
           ", 7, 0, 0, NULL, 0.01, 0.1, 1.5, 0.3, 0.2, 3000, 'w', 0.25, '0.3.0', 'GNU', 't');";
  }
  execute(db, sql);
  sqlite3_close(db);
}

TEST_F(SchemaMigrationTest, Version6FileIsMigratedToCountResultsNotTrials) {
  make_version_6_database(path_);
  const std::string trials_before =
      query_text(path_, "SELECT group_concat(point || ':' || trial) FROM trials");
  ResultStore store(path_);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "SELECT value FROM schema_meta WHERE key = 'compatible_version'"),
            std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "PRAGMA foreign_key_check"), "(no row)");
  EXPECT_EQ(query_text(path_,
                       "SELECT COUNT(*) FROM pragma_table_info('experiments') WHERE name "
                       "IN ('trials_total', 'trials_done')"),
            "0");
  EXPECT_EQ(query_text(path_,
                       "SELECT COUNT(*) FROM sqlite_schema WHERE sql LIKE '%trials_done%' "
                       "OR sql LIKE '%experiments_old%'"),
            "0");
  EXPECT_EQ(query_text(path_, "SELECT group_concat(point || ':' || trial) FROM trials"),
            trials_before);

  const auto trials = store.experiment(1);
  ASSERT_TRUE(trials);
  EXPECT_EQ(trials->computation, spec::Computation{spec::TrialsComputation{2}});
  EXPECT_EQ(trials->results_total, 4);
  EXPECT_EQ(trials->results_done, 3);
  EXPECT_EQ(trials->results_failed, 1);
  const auto map = store.experiment(2);
  ASSERT_TRUE(map);
  EXPECT_EQ(map->computation, spec::Computation{spec::StabilityComputation{}});
  EXPECT_EQ(map->status, ExperimentStatus::failed);
  EXPECT_EQ(map->status_message, "disk full");
  EXPECT_EQ(map->results_total, 2);
  EXPECT_EQ(map->results_done, 1);
  EXPECT_EQ(query_text(path_, "SELECT quote(trials_per_point) FROM experiments WHERE id = 2"),
            "NULL");
  EXPECT_EQ(store.analysed_points(2, 0, 2), std::vector<std::int64_t>{1});
  EXPECT_EQ(query_text(path_,
                       "SELECT results_total || '/' || results_done || '/' || "
                       "results_failed FROM experiment_progress WHERE id = 1"),
            "4/3/1");

  // The remade triggers count results down; storing counts them up.
  EXPECT_EQ(query_text(path_, "DELETE FROM stability WHERE experiment_id = 2", true), "(no row)");
  EXPECT_EQ(store.experiment(2)->results_done, 0);
  // The trials are a view since version 13: rows are deleted from trial_rows.
  EXPECT_EQ(query_text(path_, "DELETE FROM trial_rows WHERE experiment_id = 1 AND point = 1", true),
            "(no row)");
  EXPECT_EQ(store.experiment(1)->results_done, 2);
  EXPECT_EQ(store.insert_trials(std::vector{testing_support::make_trial(1, 1, 1)}), 1);
  EXPECT_EQ(store.experiment(1)->results_done, 3);
}

TEST_F(SchemaMigrationTest, ReadOnlyOpenOfVersion6ReadsItsCountsAsResults) {
  make_version_6_database(path_);
  ResultStore reader(path_, OpenMode::read_only);
  const auto map = reader.experiment(2);
  ASSERT_TRUE(map);
  EXPECT_EQ(map->computation, spec::Computation{spec::StabilityComputation{}});
  EXPECT_EQ(map->results_total, 2);
  EXPECT_EQ(map->results_done, 1);
  EXPECT_EQ(reader.experiment(1)->results_done, 3);
  EXPECT_EQ(reader.analysed_points(2, 0, 2), std::vector<std::int64_t>{1});
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), "6");
}

// Version 7: a trials experiment of two points with a trial each and a failed job, in the
// points table whose model may not be 'bikebot'.
void make_version_7_database(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA journal_mode = WAL; PRAGMA foreign_keys = ON;");
  const std::string ddl = read_fixture("results_v7.sql");
  ASSERT_NE(ddl.find("PRAGMA user_version = 7;"), std::string::npos);
  execute(db, ddl);
  std::string sql =
      "INSERT INTO experiments (id, name, status, status_message, spec_json, spec_hash, "
      "core_version, axes_json, seed, kind, trials_per_point, results_total, results_done, "
      "created_at, updated_at) VALUES "
      "(1, 'seven', 'running', '', '{}', 'abc', '0.4.0', '[\"speed\"]', 3, 'trials', 1, 2, 2, "
      "'2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z');"
      "INSERT INTO points (experiment_id, point, values_json, model, speed, kb2) VALUES "
      "(1, 0, '{\"speed\":2}', 'sdp', 2.0, NULL), (1, 1, '{\"speed\":3}', 'bdp', 3.0, 1.5);"
      "INSERT INTO failed_jobs VALUES (1, 1, 0, 1, 'boom', 't');";
  for (int point = 0; point < 2; ++point) {
    sql += "INSERT INTO trials VALUES (1, " + std::to_string(point) +
           ", 0, 7, 0, 0, NULL, 0.01, 0.1, 1.5, 0.3, 0.2, 3000, 'w', 0.25, '0.4.0', 'GNU', 't');";
  }
  execute(db, sql);
  sqlite3_close(db);
}

TEST_F(SchemaMigrationTest, Version7FileIsMigratedToAcceptBikebotPointsWithEveryRowIntact) {
  make_version_7_database(path_);
  const std::string points_before =
      query_text(path_,
                 "SELECT group_concat(point || ':' || model || ':' || speed || ':' || quote(kb2)) "
                 "FROM points");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM adjacent_comparison"),
            "(error: no such table: adjacent_comparison)");
  ResultStore store(path_);
  EXPECT_EQ(query_text(path_, "SELECT value FROM schema_meta WHERE key = 'compatible_version'"),
            std::to_string(kResultSchemaVersion));
  // Version 8's view: the two points differ in their one axis, speed.
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM adjacent_comparison"), "1");
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "PRAGMA foreign_key_check"), "(no row)");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM sqlite_schema WHERE sql LIKE '%points_old%'"),
            "0");
  EXPECT_EQ(query_text(path_,
                       "SELECT group_concat(point || ':' || model || ':' || speed || ':' "
                       "|| quote(kb2)) FROM points"),
            points_before);
  // The registry's columns that version 7 lacked are there, NULL for the old points.
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM points WHERE bikebot_trail IS NULL"), "2");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials"), "2");
  EXPECT_EQ(store.experiment(1)->results_done, 2);
  // The failed job's trial (point 1, trial 0) is stored too: retried, no longer a failure.
  EXPECT_EQ(store.experiment(1)->results_failed, 0);
  EXPECT_EQ(store.experiment(1)->results_retried, 1);
  EXPECT_EQ(store.point_summaries(1).size(), 2u);
  // A bikebot point is accepted now, and the foreign keys still cascade from experiments.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  execute(db,
          "PRAGMA foreign_keys = ON; INSERT INTO points (experiment_id, point, values_json, model) "
          "VALUES (1, 2, '{}', 'bikebot'); DELETE FROM experiments WHERE id = 1;");
  sqlite3_close(db);
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM points"), "0");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials"), "0");
}

// Version 8: a trials experiment of one point with a trial, in the experiments table whose
// kind may not be 'threshold'.
void make_version_8_database(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA journal_mode = WAL; PRAGMA foreign_keys = ON;");
  const std::string ddl = read_fixture("results_v8.sql");
  ASSERT_NE(ddl.find("PRAGMA user_version = 8;"), std::string::npos);
  execute(db, ddl);
  execute(db,
          "INSERT INTO experiments (id, name, status, status_message, spec_json, spec_hash, "
          "core_version, axes_json, seed, kind, trials_per_point, results_total, results_done, "
          "created_at, updated_at) VALUES "
          "(1, 'eight', 'done', 'why', '{}', 'abc', '0.5.0', '[\"speed\"]', 3, 'trials', 1, 1, 1, "
          "'2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z');"
          "INSERT INTO points (experiment_id, point, values_json, model) VALUES "
          "(1, 0, '{\"speed\":2}', 'sdp');"
          "INSERT INTO trials VALUES (1, 0, 0, 7, 1, 0, 1.5, 0.01, 0.1, 1.5, 0.3, 0.2, 150, 'w', "
          "0.25, '0.5.0', 'GNU', 't');");
  sqlite3_close(db);
}

TEST_F(SchemaMigrationTest, Version8FileIsMigratedToAcceptThresholdExperimentsWithEveryRowIntact) {
  make_version_8_database(path_);
  const std::string before =
      query_text(path_,
                 "SELECT group_concat(id || name || status || status_message || seed || kind || "
                 "trials_per_point || results_total || results_done || created_at || updated_at) "
                 "FROM experiments");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM thresholds"),
            "(error: no such table: thresholds)");
  ResultStore store(path_);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "SELECT value FROM schema_meta WHERE key = 'compatible_version'"),
            std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "PRAGMA foreign_key_check"), "(no row)");
  EXPECT_EQ(
      query_text(path_, "SELECT COUNT(*) FROM sqlite_schema WHERE sql LIKE '%experiments_old%'"),
      "0");
  EXPECT_EQ(query_text(path_,
                       "SELECT group_concat(id || name || status || status_message || seed || "
                       "kind || trials_per_point || results_total || results_done || created_at "
                       "|| updated_at) FROM experiments"),
            before);
  EXPECT_EQ(query_text(path_,
                       "SELECT COUNT(*) FROM sqlite_schema WHERE name = "
                       "'experiments_by_hash'"),
            "1");
  EXPECT_EQ(store.experiment(1)->results_done, 1);
  EXPECT_EQ(store.point_summaries(1).at(0).skids, 1);
  // The kind 'threshold' is accepted now, and deleting an experiment still cascades.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  execute(db,
          "PRAGMA foreign_keys = ON; INSERT INTO experiments (id, name, spec_json, spec_hash, "
          "core_version, seed, kind, results_total, created_at, updated_at) VALUES "
          "(2, 't', '{}', 'h', '0.5.0', 1, 'threshold', 10, 't', 't');"
          "INSERT INTO thresholds VALUES (2, 0, 'single', '{}', 'running', 0.5, 0.1, 0.9, 0.95, "
          "0, 0, 0, 0.5, 10, 0.01);"
          "DELETE FROM experiments WHERE id = 1; DELETE FROM experiments WHERE id = 2;");
  sqlite3_close(db);
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials"), "0");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM thresholds"), "0");
}

TEST_F(SchemaMigrationTest, Version9FileIsMigratedToAcceptBoundaryExperimentsWithEveryRowIntact) {
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
    execute(db, "PRAGMA journal_mode = WAL; PRAGMA foreign_keys = ON;");
    const std::string ddl = read_fixture("results_v9.sql");
    ASSERT_NE(ddl.find("PRAGMA user_version = 9;"), std::string::npos);
    execute(db, ddl);
    execute(db,
            "INSERT INTO experiments (id, name, status, status_message, spec_json, spec_hash, "
            "core_version, axes_json, seed, kind, trials_per_point, results_total, results_done, "
            "created_at, updated_at) VALUES "
            "(1, 'nine', 'done', '', '{}', 'abc', '0.5.0', '[]', 3, 'stability', NULL, 10, 0, "
            "'2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z');"
            "INSERT INTO thresholds VALUES (1, 0, 'single', '{}', 'converged', 0.5, 0.1, 0.9, "
            "0.95, 10, 5, 2, 0.5, 10, 0.01);");
    sqlite3_close(db);
  }
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM boundaries"),
            "(error: no such table: boundaries)");
  ResultStore store(path_);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "PRAGMA foreign_key_check"), "(no row)");
  EXPECT_EQ(store.experiment(1)->name, "nine");
  ASSERT_EQ(store.thresholds(1).size(), 1u);
  EXPECT_EQ(store.thresholds(1).front().skids, 5);
  // The kind 'boundary' is accepted now, and deleting an experiment cascades to its
  // boundaries.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  execute(db,
          "PRAGMA foreign_keys = ON; INSERT INTO experiments (id, name, spec_json, spec_hash, "
          "core_version, seed, kind, results_total, created_at, updated_at) VALUES "
          "(2, 'b', '{}', 'h', '0.5.0', 1, 'boundary', 10, 't', 't');"
          "INSERT INTO boundaries VALUES (2, 0, '{}', 'done', 4, 100, 33, 0.25, '[]');"
          "DELETE FROM experiments WHERE id = 2;");
  sqlite3_close(db);
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM boundaries"), "0");
}

// One experiment of version 10 with two trials at point 0 (one skids).
void make_version_10_database(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA journal_mode = WAL; PRAGMA foreign_keys = ON;");
  const std::string ddl = read_fixture("results_v10.sql");
  ASSERT_NE(ddl.find("PRAGMA user_version = 10;"), std::string::npos);
  execute(db, ddl);
  execute(db,
          "INSERT INTO experiments (id, name, status, status_message, spec_json, spec_hash, "
          "core_version, axes_json, seed, kind, trials_per_point, results_total, results_done, "
          "created_at, updated_at) VALUES "
          "(1, 'ten', 'done', '', '{}', 'abc', '0.5.0', '[]', 3, 'trials', 2, 2, 2, "
          "'2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z');"
          "INSERT INTO points (experiment_id, point, values_json, model) VALUES "
          "(1, 0, '{}', 'bikebot');"
          "INSERT INTO trials (experiment_id, point, trial, seed, skid, fell, skid_time, "
          "rms_cog_lean, max_curvature, max_steer_rate, rms_steer, rms_upper_lean, intervals, "
          "worker, run_seconds, core_version, build_flags, stored_at) VALUES "
          "(1, 0, 0, 7, 0, 0, NULL, 0.01, 0.1, 1.5, 0.3, 0.2, 3000, 'w', 0.25, '0.5.0', 'GNU', "
          "'t'),"
          "(1, 0, 1, 7, 1, 0, 2.5, 0.02, 0.5, 1.6, 0.3, 0.2, 250, 'w', 0.5, '0.5.0', 'GNU', 't');");
  sqlite3_close(db);
}

TEST_F(SchemaMigrationTest, Version10FileIsMigratedToStoreTheBalanceMetricWithEveryRowIntact) {
  make_version_10_database(path_);
  const std::string before = query_text(
      path_,
      "SELECT group_concat(trial || skid || COALESCE(skid_time, '-') || rms_cog_lean || intervals) "
      "FROM trials");
  ResultStore store(path_);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "PRAGMA foreign_key_check"), "(no row)");
  EXPECT_EQ(query_text(path_,
                       "SELECT group_concat(trial || skid || COALESCE(skid_time, '-') || "
                       "rms_cog_lean || intervals) FROM trials"),
            before);
  // The rows stored before have no balance metric (NULL: absent, not 0), and the views
  // aggregate it.
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials WHERE balance_metric IS NULL"), "2");
  const auto trials = store.trials(1);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_FALSE(trials[1].result.balance_metric.has_value());
  const PointSummary s = store.point_summaries(1).at(0);
  EXPECT_EQ(s.skids, 1);
  EXPECT_EQ(s.balance_metric_trials, 0);
  EXPECT_TRUE(std::isnan(s.balance_metric_mean));
  // New trials store theirs, and the point's aggregate is over them.
  StoredTrial t = trials[1];
  t.trial = 2;
  t.result.balance_metric = 42.0;
  store.insert_trials(std::vector{t});
  EXPECT_EQ(store.point_summaries(1).at(0).balance_metric_trials, 1);
  EXPECT_EQ(store.point_summaries(1).at(0).balance_metric_mean, 42.0);
}

TEST_F(SchemaMigrationTest, ReadOnlyOpenOfVersion10ReadsItsTrialsWithoutABalanceMetric) {
  make_version_10_database(path_);
  ResultStore store(path_, OpenMode::read_only);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), "10");  // not migrated
  const auto trials = store.trials(1);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[1].result.intervals, 250);
  EXPECT_FALSE(trials[1].result.balance_metric.has_value());
  const PointSummary s = store.point_summaries(1).at(0);
  EXPECT_EQ(s.trials, 2);
  EXPECT_EQ(s.balance_metric_trials, 0);
  EXPECT_TRUE(std::isnan(s.balance_metric_mean));
}

// One experiment of version 11 with two trials at point 0 (one skids).
void make_version_11_database(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA journal_mode = WAL; PRAGMA foreign_keys = ON;");
  const std::string ddl = read_fixture("results_v11.sql");
  ASSERT_NE(ddl.find("PRAGMA user_version = 11;"), std::string::npos);
  execute(db, ddl);
  execute(db,
          "INSERT INTO experiments (id, name, status, status_message, spec_json, spec_hash, "
          "core_version, axes_json, seed, kind, trials_per_point, results_total, results_done, "
          "created_at, updated_at) VALUES "
          "(1, 'eleven', 'done', '', '{}', 'abc', '0.5.0', '[]', 3, 'trials', 2, 2, 2, "
          "'2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z');"
          "INSERT INTO points (experiment_id, point, values_json, model) VALUES "
          "(1, 0, '{}', 'sdp'), (1, 1, '{}', 'sdp');"
          "INSERT INTO trials (experiment_id, point, trial, seed, skid, fell, skid_time, "
          "rms_cog_lean, max_curvature, max_steer_rate, rms_steer, rms_upper_lean, "
          "balance_metric, intervals, worker, run_seconds, core_version, build_flags, stored_at) "
          "VALUES "
          "(1, 0, 0, 7, 0, 0, NULL, 0.01, 0.1, 1.5, 0.3, 0.2, NULL, 3000, 'w', 0.25, '0.5.0', "
          "'GNU', 't'),"
          "(1, 0, 1, 7, 1, 0, 2.5, 0.02, 0.5, 1.6, 0.3, 0.2, NULL, 250, 'w', 0.5, '0.5.0', 'GNU', "
          "'t');");
  sqlite3_close(db);
}

TEST_F(SchemaMigrationTest, Version11FileIsMigratedToStoreSummaryBlocksWithEveryRowIntact) {
  make_version_11_database(path_);
  const std::string before = query_text(
      path_, "SELECT group_concat(trial || skid || rms_cog_lean || intervals) FROM trials");
  ResultStore store(path_);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "SELECT value FROM schema_meta WHERE key = 'compatible_version'"),
            "13");
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(
      query_text(path_,
                 "SELECT group_concat(trial || skid || rms_cog_lean || intervals) FROM trials"),
      before);
  // The old point's aggregates are as before; a point that gets a block aggregates it.
  EXPECT_EQ(store.point_summaries(1).at(0).trials, 2);
  EXPECT_EQ(store.point_summaries(1).at(0).skids, 1);
  core::TrialBlockSummary block;
  block.trials = 2;
  block.skids = 1;
  block.skid_bits = 2;
  block.skid_time.add(2.0);
  block.rms_cog_lean.add(0.04);
  block.run_seconds = 0.5;
  EXPECT_EQ(
      store.insert_trial_blocks(std::vector{StoredTrialBlock{1, 1, block, "w", "0.5.0", "GNU"}}),
      2);
  const PointSummary s = store.point_summaries(1).at(1);
  EXPECT_EQ(s.trials, 2);
  EXPECT_EQ(s.skids, 1);
  EXPECT_EQ(s.steady_trials, 1);
  EXPECT_EQ(s.rms_cog_lean_mean, 0.04);
  EXPECT_EQ(store.stored_trial_keys(1, 1, 2).size(), 2u);
}

// One experiment of version 12 with three trials at point 0 stored in two batches by two
// workers (the provenance of each row its own).
void make_version_12_database(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  execute(db, "PRAGMA journal_mode = WAL; PRAGMA foreign_keys = ON;");
  const std::string ddl = read_fixture("results_v12.sql");
  ASSERT_NE(ddl.find("PRAGMA user_version = 12;"), std::string::npos);
  execute(db, ddl);
  execute(db,
          "INSERT INTO experiments (id, name, status, status_message, spec_json, spec_hash, "
          "core_version, axes_json, seed, kind, trials_per_point, results_total, results_done, "
          "created_at, updated_at) VALUES "
          "(1, 'twelve', 'running', '', '{}', 'abc', '0.5.0', '[]', 3, 'trials', 4, 8, 3, "
          "'2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z');"
          "INSERT INTO points (experiment_id, point, values_json, model) VALUES "
          "(1, 0, '{}', 'sdp'), (1, 1, '{}', 'sdp');"
          "INSERT INTO trials (rowid, experiment_id, point, trial, seed, skid, fell, skid_time, "
          "rms_cog_lean, max_curvature, max_steer_rate, rms_steer, rms_upper_lean, "
          "balance_metric, intervals, worker, run_seconds, core_version, build_flags, stored_at) "
          "VALUES "
          "(5, 1, 0, 2, 7, 0, 0, NULL, 0.01, 0.1, 1.5, 0.3, 0.2, NULL, 3000, 'w1', 0.25, "
          "'0.5.0', 'GNU', '2026-01-01T00:00:10.000Z'),"
          "(6, 1, 0, 0, 7, 1, 1, 2.5, 0.02, 0.5, 1.6, 0.3, 0.2, 4.5, 250, 'w2', 0.5, '0.5.0', "
          "'GNU', '2026-01-01T00:00:10.000Z'),"
          "(9, 1, 0, 1, 7, 0, 0, NULL, 0.03, 0.2, 1.7, 0.3, 0.2, NULL, 3000, 'w1', 0.75, "
          "'0.5.0', 'GNU', '2026-01-01T00:00:20.000Z');");
  sqlite3_close(db);
}

TEST_F(SchemaMigrationTest, Version12FileIsMigratedToSharedProvenanceWithEveryRowIntact) {
  make_version_12_database(path_);
  const std::string every_column =
      "SELECT group_concat(line, ';') FROM (SELECT experiment_id || ',' || point || ',' || "
      "trial || ',' || seed || ',' || skid || ',' || fell || ',' || quote(skid_time) || ',' || "
      "quote(rms_cog_lean) || ',' || quote(max_curvature) || ',' || quote(max_steer_rate) || "
      "',' || quote(rms_steer) || ',' || quote(rms_upper_lean) || ',' || "
      "quote(balance_metric) || ',' || intervals || ',' || worker || ',' || run_seconds || ',' "
      "|| core_version || ',' || build_flags || ',' || stored_at AS line FROM trials "
      "ORDER BY point, trial)";
  const std::string before = query_text(path_, every_column);
  const std::string summary_before =
      query_text(path_,
                 "SELECT trials || skid_pct || rms_cog_lean_mean FROM point_summary "
                 "WHERE experiment_id = 1 AND point = 0");
  ResultStore store(path_);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), std::to_string(kResultSchemaVersion));
  EXPECT_EQ(query_text(path_, "SELECT value FROM schema_meta WHERE key = 'compatible_version'"),
            "13");
  EXPECT_EQ(query_text(path_, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM pragma_foreign_key_check"), "0");
  // Every column of every trial reads as before, through the view; the rows keep their
  // rowids (storing order); one provenance row per worker and batch.
  EXPECT_EQ(query_text(path_, every_column), before);
  EXPECT_EQ(
      query_text(path_,
                 "SELECT group_concat(rowid) FROM (SELECT rowid FROM trial_rows ORDER BY rowid)"),
      "5,6,9");
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM provenance"), "3");
  EXPECT_EQ(query_text(path_, "SELECT type FROM sqlite_schema WHERE name = 'trials'"), "view");
  EXPECT_EQ(query_text(path_,
                       "SELECT trials || skid_pct || rms_cog_lean_mean FROM "
                       "point_summary WHERE experiment_id = 1 AND point = 0"),
            summary_before);
  // The store goes on from there: a new trial is stored and counted, a deletion by hand too.
  StoredTrial t = store.trials(1).at(0);
  t.trial = 3;
  t.worker = "w3";
  EXPECT_EQ(store.insert_trials(std::vector{t}), 1);
  EXPECT_EQ(store.experiment(1)->results_done, 4);
  EXPECT_EQ(store.trials(1).back().worker, "w3");
  EXPECT_EQ(store.stored_trial_keys(1).size(), 4u);
  EXPECT_EQ(query_text(path_, "DELETE FROM trial_rows WHERE experiment_id = 1 AND trial = 0", true),
            "(no row)");
  EXPECT_EQ(store.experiment(1)->results_done, 3);
}

TEST_F(SchemaMigrationTest, ReadOnlyOpenOfVersion12ReadsItsTrialsAsTheyAre) {
  make_version_12_database(path_);
  ResultStore store(path_, OpenMode::read_only);
  EXPECT_EQ(query_text(path_, "PRAGMA user_version"), "12");  // not migrated
  const auto trials = store.trials(1);
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[0].worker, "w2");
  EXPECT_EQ(trials[1].run_seconds, 0.75);
  EXPECT_EQ(store.stored_trial_keys(1).size(), 3u);
  EXPECT_EQ(store.trial_outcomes(1).at(0).skid, true);
}

}  // namespace
}  // namespace bikeofc::storage
