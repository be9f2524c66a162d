// ResultStore on real SQLite files: trials stored once, aggregates as [M] reports them,
// experiments kept apart, and everything still there after reopening.

#include "bikeofc/storage/result_store.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <set>

#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class ResultStoreTest : public testing::Test {
 protected:
  static spec::ExperimentSpec speed_sweep(int points = 3, int trials = 10,
                                          const std::string& name = "speed") {
    return testing_support::speed_sweep(points, trials, name);
  }

  static StoredTrial trial(std::int64_t experiment, std::int64_t point, std::int64_t index,
                           bool skid = false, double lean = 0.02, double curvature = 0.1) {
    StoredTrial t;
    t.experiment_id = experiment;
    t.point = point;
    t.trial = index;
    t.seed = 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(index);  // > 2^63: sign bit set
    t.result.skid = skid;
    t.result.fell = false;
    if (skid) t.result.skid_time = 12.34;
    t.result.rms_cog_lean = lean;
    t.result.max_curvature = curvature;
    t.result.max_steer_rate = 1.5 + 0.1 * static_cast<double>(index);
    t.result.rms_steer = 1.0 / 3.0;
    t.result.rms_upper_lean = 0.1 + 0.2;
    t.result.intervals = 3000;
    t.worker = "worker-a";
    t.run_seconds = 0.25;
    t.core_version = "0.1.0";
    t.build_flags = "GNU-12 Release";
    return t;
  }

  // A value from the point_summary view, as a user of the sqlite3 shell would read it.
  double view_value(const std::string& column, std::int64_t experiment, std::int64_t point) {
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open_v2(path_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    sqlite3_stmt* statement = nullptr;
    const std::string sql =
        "SELECT " + column + " FROM point_summary WHERE experiment_id = ? AND point = ?";
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr), SQLITE_OK)
        << sqlite3_errmsg(db);
    sqlite3_bind_int64(statement, 1, experiment);
    sqlite3_bind_int64(statement, 2, point);
    double value = std::nan("");
    if (sqlite3_step(statement) == SQLITE_ROW && sqlite3_column_type(statement, 0) != SQLITE_NULL) {
      value = sqlite3_column_double(statement, 0);
    }
    sqlite3_finalize(statement);
    sqlite3_close(db);
    return value;
  }

  testing_support::TemporaryDirectory temporary_;  // removed afterwards, also after a failure
  const fs::path& directory_ = temporary_.path();
  std::string path_ = (directory_ / "results.db").string();
};

std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

TEST_F(ResultStoreTest, TrialsRoundTripEveryField) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  std::vector<StoredTrial> batch = {trial(id, 0, 0), trial(id, 0, 1, true), trial(id, 2, 5)};
  batch[0].result.rms_cog_lean = 0.1 + 0.2;
  batch[2].result.fell = true;
  ASSERT_EQ(store.insert_trials(batch), 3);
  const auto stored = store.trials(id);
  ASSERT_EQ(stored.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto &a = stored[i], &b = batch[i];
    EXPECT_EQ(a.experiment_id, b.experiment_id);
    EXPECT_EQ(a.point, b.point);
    EXPECT_EQ(a.trial, b.trial);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.result.skid, b.result.skid);
    EXPECT_EQ(a.result.fell, b.result.fell);
    ASSERT_EQ(a.result.skid_time.has_value(), b.result.skid_time.has_value());
    if (b.result.skid_time) {
      EXPECT_EQ(bits(*a.result.skid_time), bits(*b.result.skid_time));
    }
    EXPECT_EQ(bits(a.result.rms_cog_lean), bits(b.result.rms_cog_lean));
    EXPECT_EQ(bits(a.result.max_curvature), bits(b.result.max_curvature));
    EXPECT_EQ(bits(a.result.max_steer_rate), bits(b.result.max_steer_rate));
    EXPECT_EQ(bits(a.result.rms_steer), bits(b.result.rms_steer));
    EXPECT_EQ(bits(a.result.rms_upper_lean), bits(b.result.rms_upper_lean));
    EXPECT_EQ(a.result.intervals, b.result.intervals);
    EXPECT_EQ(a.worker, b.worker);
    EXPECT_EQ(a.run_seconds, b.run_seconds);
    EXPECT_EQ(a.core_version, b.core_version);
    EXPECT_EQ(a.build_flags, b.build_flags);
  }
}

TEST_F(ResultStoreTest, NonFiniteResultsReadBackAsNaN) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  StoredTrial fallen = trial(id, 0, 0, true);
  fallen.result.fell = true;
  fallen.result.rms_cog_lean = std::nan("");
  ASSERT_EQ(store.insert_trials(std::vector{fallen}), 1);
  EXPECT_TRUE(std::isnan(store.trials(id).at(0).result.rms_cog_lean));
}

TEST_F(ResultStoreTest, DuplicateTrialIsStoredOnceAndNotCounted) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  EXPECT_EQ(store.insert_trials(std::vector{trial(id, 0, 0), trial(id, 0, 1)}), 2);
  StoredTrial again = trial(id, 0, 1);
  again.worker = "worker-b";  // the same trial from another worker: the first one stays
  EXPECT_EQ(store.insert_trials(std::vector{again, trial(id, 0, 2)}), 1);
  EXPECT_EQ(store.insert_trials(std::vector{trial(id, 0, 0)}), 0);
  const auto stored = store.trials(id);
  ASSERT_EQ(stored.size(), 3u);
  EXPECT_EQ(stored[1].worker, "worker-a");
  EXPECT_EQ(store.experiment(id)->results_done, 3);
}

TEST_F(ResultStoreTest, DuplicateWithinOneBatchIsStoredOnce) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  EXPECT_EQ(store.insert_trials(std::vector{trial(id, 1, 4), trial(id, 1, 4)}), 1);
  EXPECT_EQ(store.experiment(id)->results_done, 1);
}

TEST_F(ResultStoreTest, TrialOfAnUnknownPointFailsTheWholeBatch) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(3), "0.1.0");
  EXPECT_THROW(store.insert_trials(std::vector{trial(id, 0, 0), trial(id, 7, 0)}),
               std::runtime_error);
  EXPECT_THROW(store.insert_trials(std::vector{trial(id + 1, 0, 0)}), std::runtime_error);
  EXPECT_TRUE(store.trials(id).empty());
  EXPECT_EQ(store.experiment(id)->results_done, 0);
}

TEST_F(ResultStoreTest, WilsonIntervalsOfNoneAndAllMatchHandComputedValues) {
  // 40-digit decimal arithmetic: 0 of 10 [0, 27.75327998628892] %, 10 of 10
  // [72.24672001371108, 100] %; the ends are clamped to [0, 100] %.
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  std::vector<StoredTrial> batch;
  for (int i = 0; i < 10; ++i) {
    batch.push_back(trial(id, 0, i, /*skid=*/false));
    batch.push_back(trial(id, 2, i, /*skid=*/true));
  }
  store.insert_trials(batch);
  const auto summaries = store.point_summaries(id);
  EXPECT_EQ(summaries[0].skid_ci_low, 0.0);
  EXPECT_NEAR(summaries[0].skid_ci_high, 27.75327998628892045, 1e-12);  // absolute, in %
  EXPECT_NEAR(summaries[2].skid_ci_low, 72.24672001371107955, 1e-12);
  EXPECT_NEAR(summaries[2].skid_ci_high, 100.0, 1e-12);
  EXPECT_LE(summaries[2].skid_ci_high, 100.0);
  EXPECT_TRUE(std::isnan(summaries[1].skid_ci_low));  // no trials
  EXPECT_TRUE(std::isnan(summaries[1].skid_ci_high));
}

TEST_F(ResultStoreTest, PointSummaryHasWilsonIntervalInStoreAndView) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  std::vector<StoredTrial> batch;
  for (int i = 0; i < 10; ++i) batch.push_back(trial(id, 1, i, /*skid=*/i < 3));
  store.insert_trials(batch);
  const auto summaries = store.point_summaries(id);
  ASSERT_EQ(summaries.size(), 3u);
  const PointSummary& s = summaries[1];
  EXPECT_EQ(s.trials, 10);
  EXPECT_EQ(s.skids, 3);
  EXPECT_EQ(s.steady_trials, 7);
  EXPECT_DOUBLE_EQ(s.skid_pct, 30.0);
  EXPECT_NEAR(s.skid_ci_low, 10.77912674063010339, 1e-12);
  EXPECT_NEAR(s.skid_ci_high, 60.32218525388546479, 1e-12);
  EXPECT_NEAR(view_value("skid_pct", id, 1), 30.0, 1e-12);
  EXPECT_NEAR(view_value("skid_ci_low", id, 1), 10.77912674063010339, 1e-12);
  EXPECT_NEAR(view_value("skid_ci_high", id, 1), 60.32218525388546479, 1e-12);
  // Points without trials are listed, with undefined aggregates.
  EXPECT_EQ(summaries[0].trials, 0);
  EXPECT_TRUE(std::isnan(summaries[0].skid_pct));
  EXPECT_TRUE(std::isnan(summaries[0].rms_cog_lean_mean));
  EXPECT_EQ(view_value("trials", id, 0), 0.0);
}

TEST_F(ResultStoreTest, MeanAndSdAreOverNonSkidTrialsOnly) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  // Non-skid lean 0.01, 0.02, 0.04 (mean 0.0233..., sd 0.0152752523165195); skid trials
  // with wild values must not count.
  store.insert_trials(
      std::vector{trial(id, 2, 0, false, 0.01, 0.1), trial(id, 2, 1, false, 0.02, 0.2),
                  trial(id, 2, 2, false, 0.04, 0.3), trial(id, 2, 3, true, 5.0, 9.0),
                  trial(id, 2, 4, true, 7.0, 8.0)});
  const PointSummary s = store.point_summaries(id).at(2);
  EXPECT_NEAR(s.rms_cog_lean_mean, 0.07 / 3.0, 1e-15);  // absolute
  EXPECT_NEAR(s.rms_cog_lean_sd, 0.015275252316519466, 1e-15);
  EXPECT_NEAR(s.max_curvature_mean, 0.2, 1e-15);
  EXPECT_NEAR(s.max_curvature_sd, 0.1, 1e-15);
  EXPECT_NEAR(s.max_steer_rate_mean, 1.6, 1e-15);
  EXPECT_EQ(s.steady_trials, 3);
  EXPECT_NEAR(view_value("rms_cog_lean_mean", id, 2), s.rms_cog_lean_mean, 1e-15);
  EXPECT_NEAR(view_value("rms_cog_lean_sd", id, 2), s.rms_cog_lean_sd, 1e-15);
  EXPECT_NEAR(view_value("max_curvature_sd", id, 2), 0.1, 1e-15);
}

TEST_F(ResultStoreTest, BalanceMetricIsAggregatedOverEveryTrialThatHasOneSkidsIncluded) {
  // [W]'s BM 10, 20, 40 N m (two of the trials skid: their BM up to the skid counts) and one
  // trial without one: n = 3, mean 70/3, sd 15.275252316519467, and the t interval
  // mean -+ t(0.975, 2) sd / sqrt(3), t(0.975, 2) = 4.302652729749464 (computed in Python).
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  std::vector<StoredTrial> batch{trial(id, 2, 0, false), trial(id, 2, 1, true),
                                 trial(id, 2, 2, true), trial(id, 2, 3, false)};
  batch[0].result.balance_metric = 10.0;
  batch[1].result.balance_metric = 20.0;
  batch[2].result.balance_metric = 40.0;
  store.insert_trials(batch);
  const auto summaries = store.point_summaries(id);
  const PointSummary& s = summaries.at(2);
  EXPECT_EQ(s.balance_metric_trials, 3);
  EXPECT_NEAR(s.balance_metric_mean, 70.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.balance_metric_sd, 15.275252316519467, 1e-12);
  EXPECT_NEAR(s.balance_metric_ci_low, -14.612497002634282, 1e-9);
  EXPECT_NEAR(s.balance_metric_ci_high, 61.27916366930094, 1e-9);
  EXPECT_NEAR(view_value("balance_metric_sd", id, 2), s.balance_metric_sd, 1e-15);
  // A point whose trials have none (the SDP's, the BDP's) has none: no trials, NaN, not 0.
  EXPECT_EQ(summaries.at(0).balance_metric_trials, 0);
  EXPECT_TRUE(std::isnan(summaries.at(0).balance_metric_mean));
  EXPECT_TRUE(std::isnan(summaries.at(0).balance_metric_ci_low));
  // Stored and read back as it was: present where given, absent (NULL) elsewhere.
  const auto rows = store.trials(id, 2);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[2].result.balance_metric, std::optional<double>(40.0));
  EXPECT_FALSE(rows[3].result.balance_metric.has_value());
  EXPECT_EQ(testing_support::query_text(path_,
                                        "SELECT COUNT(*) FROM trials WHERE balance_metric IS NULL"),
            "1");
}

TEST_F(ResultStoreTest, SdIsUndefinedForASingleNonSkidTrial) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  store.insert_trials(std::vector{trial(id, 0, 0, false, 0.03)});
  const PointSummary s = store.point_summaries(id).at(0);
  EXPECT_EQ(s.rms_cog_lean_mean, 0.03);
  EXPECT_TRUE(std::isnan(s.rms_cog_lean_sd));
  EXPECT_TRUE(std::isnan(view_value("rms_cog_lean_sd", id, 0)));
}

TEST_F(ResultStoreTest, StoredTrialKeysAreSortedByPointThenTrial) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  store.insert_trials(
      std::vector{trial(id, 2, 1), trial(id, 0, 9), trial(id, 2, 0), trial(id, 0, 3)});
  const std::vector<std::pair<std::int64_t, std::int64_t>> expected = {
      {0, 3}, {0, 9}, {2, 0}, {2, 1}};
  EXPECT_EQ(store.stored_trial_keys(id), expected);
}

TEST_F(ResultStoreTest, PointsHaveTheirParameterColumnsFilled) {
  ResultStore store(path_);
  const auto spec = speed_sweep(3);
  const auto id = store.create_experiment(spec, "0.1.0");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  ASSERT_EQ(
      sqlite3_prepare_v2(db,
                         "SELECT point, speed_fraction, speed, damping, noise, noise_sensor, "
                         "values_json, model FROM points WHERE experiment_id = ? ORDER BY point",
                         -1, &statement, nullptr),
      SQLITE_OK);
  sqlite3_bind_int64(statement, 1, id);
  int rows = 0;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    const auto point = spec.point(rows);
    EXPECT_EQ(sqlite3_column_int64(statement, 0), rows);
    EXPECT_EQ(sqlite3_column_double(statement, 1), point.point.controller.speed_fraction);
    EXPECT_EQ(sqlite3_column_double(statement, 2), 4.3);
    EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(statement, 3)), "literal");
    EXPECT_EQ(sqlite3_column_double(statement, 4), 0.015);
    EXPECT_EQ(sqlite3_column_double(statement, 5), 0.015);
    EXPECT_EQ(json::parse(reinterpret_cast<const char*>(sqlite3_column_text(statement, 6))),
              point.values);
    EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(statement, 7)), "sdp");
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  sqlite3_finalize(statement);
  sqlite3_close(db);
}

TEST_F(ResultStoreTest, EveryPointParameterHasAColumn) {
  { ResultStore store(path_); }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT name FROM pragma_table_info('points')", -1, &statement,
                               nullptr),
            SQLITE_OK);
  std::set<std::string> columns;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    columns.insert(reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)));
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  for (const auto& name : spec::point_parameter_names()) EXPECT_TRUE(columns.count(name)) << name;
}

TEST_F(ResultStoreTest, ExperimentRowDescribesTheSpec) {
  ResultStore store(path_);
  const auto spec = speed_sweep(3, 10, "window");
  const auto id = store.create_experiment(spec, "0.1.0");
  const auto row = store.experiment(id);
  ASSERT_TRUE(row.has_value());
  EXPECT_EQ(row->name, "window");
  EXPECT_EQ(row->status, ExperimentStatus::queued);
  EXPECT_EQ(row->status_message, "");
  EXPECT_EQ(row->spec_hash, spec.hash);
  EXPECT_EQ(json::parse(row->spec_json), spec.document);
  EXPECT_EQ(row->core_version, "0.1.0");
  EXPECT_EQ(row->results_total, 30);
  EXPECT_EQ(row->computation, spec::Computation{spec::TrialsComputation{10}});
  EXPECT_EQ(row->results_done, 0);
  EXPECT_EQ(row->axes, std::vector<std::string>{"speed_fraction"});
  EXPECT_EQ(row->created_at.size(), std::string("2026-01-31T12:00:00.000Z").size());
  EXPECT_EQ(row->created_at.back(), 'Z');
  EXPECT_FALSE(store.experiment(id + 1).has_value());
}

TEST_F(ResultStoreTest, StatusChangesAndUnknownStatusIsRefused) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  store.set_status(id, ExperimentStatus::running);
  EXPECT_EQ(store.experiment(id)->status, ExperimentStatus::running);
  EXPECT_THROW(experiment_status_from_string("paused"), std::invalid_argument);
  EXPECT_THROW(store.set_status(id + 5, ExperimentStatus::done), std::runtime_error);
}

TEST_F(ResultStoreTest, FailedJobsCountTheirTrialsOnce) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  store.record_failed_job(id, 1, 0, 5, "DARE has no stabilising solution");
  store.record_failed_job(id, 1, 0, 5, "DARE has no stabilising solution");  // reported again
  store.record_failed_job(id, 2, 5, 5, "worker crashed");
  EXPECT_EQ(store.experiment(id)->results_failed, 10);
}

TEST_F(ResultStoreTest, TwoExperimentsDoNotMix) {
  ResultStore store(path_);
  const auto a = store.create_experiment(speed_sweep(3, 10, "a"), "0.1.0");
  const auto b = store.create_experiment(speed_sweep(2, 10, "b"), "0.1.0");
  ASSERT_NE(a, b);
  store.insert_trials(std::vector{trial(a, 0, 0, true), trial(a, 0, 1, true), trial(b, 0, 0, false),
                                  trial(b, 1, 0, false)});
  EXPECT_EQ(store.trials(a).size(), 2u);
  EXPECT_EQ(store.trials(b).size(), 2u);
  EXPECT_EQ(store.point_summaries(a).size(), 3u);
  EXPECT_EQ(store.point_summaries(b).size(), 2u);
  EXPECT_EQ(store.point_summaries(a)[0].skids, 2);
  EXPECT_EQ(store.point_summaries(b)[0].skids, 0);
  EXPECT_EQ(store.experiment(a)->results_done, 2);
  EXPECT_EQ(store.experiment(b)->results_done, 2);
  const auto rows = store.experiments();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].name, "a");
  EXPECT_EQ(rows[1].name, "b");
}

TEST_F(ResultStoreTest, ReopeningTheFileKeepsEverything) {
  std::int64_t id = 0;
  {
    ResultStore store(path_);
    id = store.create_experiment(speed_sweep(), "0.1.0");
    store.insert_trials(std::vector{trial(id, 0, 0), trial(id, 1, 0, true)});
    store.set_status(id, ExperimentStatus::done);
  }
  ResultStore reopened(path_);
  ASSERT_TRUE(reopened.experiment(id).has_value());
  EXPECT_EQ(reopened.experiment(id)->status, ExperimentStatus::done);
  EXPECT_EQ(reopened.experiment(id)->results_done, 2);
  EXPECT_EQ(reopened.trials(id).size(), 2u);
  EXPECT_EQ(reopened.insert_trials(std::vector{trial(id, 0, 0)}), 0);  // still known
}

TEST_F(ResultStoreTest, ReadOnlyStoreReadsButNeverWrites) {
  std::int64_t id = 0;
  {
    ResultStore store(path_);
    id = store.create_experiment(speed_sweep(), "0.1.0");
    store.insert_trials(std::vector{trial(id, 0, 0)});
  }
  ResultStore reader(path_, OpenMode::read_only);
  EXPECT_EQ(reader.trials(id).size(), 1u);
  EXPECT_EQ(reader.point_summaries(id).size(), 3u);
  EXPECT_THROW(reader.insert_trials(std::vector{trial(id, 0, 1)}), std::logic_error);
}

TEST_F(ResultStoreTest, ReadOnlyOpenOfAMissingFileFailsAndCreatesNothing) {
  try {
    ResultStore reader(path_, OpenMode::read_only);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("does not exist"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(fs::exists(path_));
}

TEST_F(ResultStoreTest, BadPathGivesAClearRuntimeError) {
  const std::string bad = (directory_ / "no-such-dir" / "results.db").string();
  try {
    ResultStore store(bad);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(bad), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("cannot open"), std::string::npos) << error.what();
  }
}

TEST_F(ResultStoreTest, ForeignSqliteFileIsRefused) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE other (x)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_THROW(ResultStore store(path_), std::runtime_error);
  EXPECT_THROW(ResultStore store(path_, OpenMode::read_only), std::runtime_error);
}

TEST_F(ResultStoreTest, DatabaseIsInWalModeWithTheSchemaVersion) {
  { ResultStore store(path_); }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &statement, nullptr);
  ASSERT_EQ(sqlite3_step(statement), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)), "wal");
  sqlite3_finalize(statement);
  sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &statement, nullptr);
  ASSERT_EQ(sqlite3_step(statement), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(statement, 0), kResultSchemaVersion);
  sqlite3_finalize(statement);
  sqlite3_close(db);
}

TEST_F(ResultStoreTest, TwoStoresOnOneFileSeeEachOthersTrials) {
  ResultStore writer(path_);
  ResultStore other(path_);
  const auto id = writer.create_experiment(speed_sweep(), "0.1.0");
  writer.insert_trials(std::vector{trial(id, 0, 0)});
  EXPECT_EQ(other.insert_trials(std::vector{trial(id, 0, 0), trial(id, 0, 1)}), 1);
  EXPECT_EQ(writer.experiment(id)->results_done, 2);
}

}  // namespace
}  // namespace bikeofc::storage

// ---- Stability experiments ("kind": "stability") ----------------------------------------

namespace bikeofc::storage {
namespace {

spec::ExperimentSpec stability_sweep() {
  return spec::parse_experiment(json{{"name", "map"},
                                     {"model", "sdp"},
                                     {"kind", "stability"},
                                     {"parameters", {{"controller", "pd_delay"}, {"speed", 2.0}}},
                                     {"sweep", {{"kb2", {1.0, 3.0, 5.0}}}}});
}

StoredStability analysis(std::int64_t experiment, std::int64_t point, bool continuous) {
  core::PointStability stability;
  stability.sampled = {1.0 - 0.1 / 3.0, true, 0, 0, 0.01, 84};
  if (continuous) {
    stability.continuous = core::ContinuousStability{.spectral_abscissa = -1.0 / 7.0,
                                                     .rightmost_frequency = 6.5,
                                                     .stable = true,
                                                     .residual = 1e-17};
  }
  // Strings initialised rather than assigned: GCC 12 at -O3 warns falsely (-Wrestrict) about
  // assigning these short literals.
  return StoredStability{.experiment_id = experiment,
                         .point = point,
                         .stability = stability,
                         .worker = "w",
                         .run_seconds = 0.002,
                         .core_version = "0.1.0",
                         .build_flags = "flags"};
}

// A stability experiment's row has no trials: its kind, no trials_per_point, and its totals
// count analyses (under schema version 6 it was "1 trial per point", trials_done).
TEST_F(ResultStoreTest, AStabilityExperimentsRowHasNoTrialsAndCountsAnalyses) {
  ResultStore store(path_);
  const std::int64_t id = store.create_experiment(stability_sweep(), "0.1.0");
  EXPECT_EQ(testing_support::query_text(
                path_,
                "SELECT kind || ' ' || quote(trials_per_point) || ' ' || results_total || "
                "' ' || results_done FROM experiments WHERE id = " +
                    std::to_string(id)),
            "stability NULL 3 0");
  EXPECT_EQ(store.experiment(id)->computation, spec::Computation{spec::StabilityComputation{}});
  EXPECT_EQ(store.insert_stability(std::vector<StoredStability>{analysis(id, 1, false)}), 1);
  EXPECT_EQ(testing_support::query_text(
                path_, "SELECT results_done FROM experiments WHERE id = " + std::to_string(id)),
            "1");
  // A deletion by hand is counted down by the trigger.
  EXPECT_EQ(testing_support::query_text(
                path_, "DELETE FROM stability WHERE experiment_id = " + std::to_string(id), true),
            "(no row)");
  EXPECT_EQ(store.experiment(id)->results_done, 0);
  // The schema refuses a stability row with a trial count, and a trials row without one.
  EXPECT_NE(
      testing_support::query_text(
          path_, "UPDATE experiments SET trials_per_point = 1 WHERE id = " + std::to_string(id),
          true)
          .find("CHECK constraint failed"),
      std::string::npos);
  const std::int64_t trials = store.create_experiment(speed_sweep(2, 5, "trials"), "0.1.0");
  EXPECT_NE(
      testing_support::query_text(
          path_,
          "UPDATE experiments SET trials_per_point = NULL WHERE id = " + std::to_string(trials),
          true)
          .find("CHECK constraint failed"),
      std::string::npos);
}

TEST_F(ResultStoreTest, StabilityRowsRoundTripAreStoredOnceAndCountAsDone) {
  ResultStore store(path_);
  const std::int64_t id = store.create_experiment(stability_sweep(), "0.1.0");
  const auto experiment = store.experiment(id);
  ASSERT_TRUE(experiment);
  EXPECT_TRUE(std::holds_alternative<spec::StabilityComputation>(experiment->computation));
  EXPECT_EQ(experiment->results_total, 3);
  const std::vector<StoredStability> rows = {analysis(id, 0, true), analysis(id, 2, false)};
  EXPECT_EQ(store.insert_stability(rows), 2);
  EXPECT_EQ(store.insert_stability(rows), 0);  // already stored: ignored, not counted again
  EXPECT_EQ(store.experiment(id)->results_done, 2);
  // Analysed points, not "trial 0" of each point.
  EXPECT_TRUE(store.stored_trial_keys(id).empty());
  EXPECT_EQ(store.analysed_points(id, 0, 3), (std::vector<std::int64_t>{0, 2}));
  EXPECT_EQ(store.analysed_points(id, 1, 2), (std::vector<std::int64_t>{}));

  const std::vector<PointStabilityRow> read = store.point_stabilities(id);
  ASSERT_EQ(read.size(), 3u);
  EXPECT_EQ(read[1].values, json({{"kb2", 3.0}}));
  EXPECT_FALSE(read[1].stability.has_value());  // not analysed yet
  ASSERT_TRUE(read[0].stability && read[2].stability);
  const core::PointStability& a = *read[0].stability;
  EXPECT_EQ(bits(a.sampled.spectral_radius), bits(1.0 - 0.1 / 3.0));
  EXPECT_TRUE(a.sampled.stable);
  EXPECT_EQ(a.sampled.dimension, 84);
  ASSERT_TRUE(a.continuous.has_value());
  EXPECT_EQ(bits(a.continuous->spectral_abscissa), bits(-1.0 / 7.0));
  EXPECT_EQ(a.continuous->rightmost_frequency, 6.5);
  EXPECT_TRUE(a.continuous->stable);
  EXPECT_EQ(bits(a.continuous->residual), bits(1e-17));
  EXPECT_FALSE(read[2].stability->continuous.has_value());  // an OFC point: NULL continuous columns
  EXPECT_EQ(testing_support::query_text(
                path_,
                "SELECT quote(spectral_abscissa) || quote(continuous_stable) FROM "
                "stability WHERE point = 2"),
            "NULLNULL");
}

TEST_F(ResultStoreTest, StabilityOfAnUnknownPointFailsTheWholeBatch) {
  ResultStore store(path_);
  const std::int64_t id = store.create_experiment(stability_sweep(), "0.1.0");
  const std::vector<StoredStability> rows = {analysis(id, 0, true), analysis(id, 7, true)};
  EXPECT_THROW(store.insert_stability(rows), std::runtime_error);
  EXPECT_EQ(store.experiment(id)->results_done, 0);
  EXPECT_FALSE(store.point_stabilities(id)[0].stability.has_value());
}

TEST_F(ResultStoreTest, RiderPointsStoreTheirSubjectAndGains) {
  ResultStore store(path_);
  json document{{"name", "riders"},
                {"model", "sdp"},
                {"trials", 1},
                {"parameters", {{"controller", "pd_delay"}, {"kb2", 5.0}}},
                {"sweep", {{"subject", {"D", "E"}}}}};
  const std::int64_t id = store.create_experiment(spec::parse_experiment(document), "0.1.0");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(
                db,
                "SELECT controller, subject, kb1, kb2, tau3 FROM points WHERE experiment_id = ? "
                "ORDER BY point",
                -1, &statement, nullptr),
            SQLITE_OK);
  sqlite3_bind_int64(statement, 1, id);
  std::vector<std::string> subjects;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)), "pd_delay");
    // kb2 differs from both subjects' published value: the point is a custom rider.
    subjects.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(statement, 1)));
    EXPECT_EQ(sqlite3_column_double(statement, 3), 5.0);
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  EXPECT_EQ(subjects, (std::vector<std::string>{"custom", "custom"}));
}

}  // namespace
}  // namespace bikeofc::storage
