// The trials' provenance (schema version 13): stored once per worker and batch in the
// provenance table, named by each row of trial_rows, and read back per trial, through the
// `trials` view and ResultStore::trials, exactly as it was given.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::make_trial;
using testing_support::query_text;
using testing_support::speed_sweep;
using testing_support::TemporaryDirectory;

StoredTrial trial_of(std::int64_t experiment, std::int64_t trial, const std::string& worker,
                     const std::string& build_flags) {
  StoredTrial t = make_trial(experiment, trial % 3, trial / 3);
  t.worker = worker;
  t.build_flags = build_flags;
  t.run_seconds = 0.001 * static_cast<double>(trial);
  return t;
}

TEST(TrialProvenance, IsOneRowPerWorkerAndBatchAndReadsBackPerTrial) {
  TemporaryDirectory dir;
  const std::string path = (dir.path() / "provenance.db").string();
  ResultStore store(path);
  const std::int64_t id = store.create_experiment(speed_sweep(3, 100), "0.1.0");
  // One batch from three workers, interleaved (two of them differ only in build flags).
  std::vector<StoredTrial> batch;
  const std::vector<std::pair<std::string, std::string>> sources = {
      {"host-a/1", "GNU-12 Release"}, {"host-b/2", "GNU-12 Release"}, {"host-a/1", "other"}};
  for (int trial = 0; trial < 150; ++trial) {
    const auto& [worker, flags] = sources[static_cast<std::size_t>(trial * 7 % 3)];
    batch.push_back(trial_of(id, trial, worker, flags));
  }
  ASSERT_EQ(store.insert_trials(batch), 150);
  EXPECT_EQ(query_text(path, "SELECT COUNT(*) FROM provenance"), "3");
  // A second batch from one of them: a row of its own (its stored_at is that batch's).
  std::vector<StoredTrial> second;
  for (int trial = 150; trial < 160; ++trial)
    second.push_back(trial_of(id, trial, "host-b/2", "x"));
  ASSERT_EQ(store.insert_trials(second), 10);
  EXPECT_EQ(query_text(path, "SELECT COUNT(*) FROM provenance"), "4");
  // A batch whose every row is stored already adds nothing that a row names; a rolled back
  // one (an unknown point) adds nothing at all.
  std::vector<StoredTrial> bad = second;
  bad.back().point = 99;
  EXPECT_THROW(store.insert_trials(bad), std::runtime_error);
  EXPECT_EQ(query_text(path, "SELECT COUNT(*) FROM provenance"), "4");

  // Every trial reads back with its own worker, build flags and run time.
  std::vector<StoredTrial> all = batch;
  all.insert(all.end(), second.begin(), second.end());
  const std::vector<StoredTrial> read = store.trials(id);
  ASSERT_EQ(read.size(), all.size());
  for (const StoredTrial& want : all) {
    const auto got = std::find_if(read.begin(), read.end(), [&](const StoredTrial& t) {
      return t.point == want.point && t.trial == want.trial;
    });
    ASSERT_NE(got, read.end());
    EXPECT_EQ(got->worker, want.worker);
    EXPECT_EQ(got->build_flags, want.build_flags);
    EXPECT_EQ(got->core_version, want.core_version);
    EXPECT_EQ(got->run_seconds, want.run_seconds);
  }
  // The view has version 12's columns, in its order; the rows name a provenance that exists.
  EXPECT_EQ(query_text(path, "SELECT group_concat(name) FROM pragma_table_info('trials')"),
            "experiment_id,point,trial,seed,skid,fell,skid_time,rms_cog_lean,max_curvature,"
            "max_steer_rate,rms_steer,rms_upper_lean,balance_metric,intervals,worker,"
            "run_seconds,core_version,build_flags,stored_at");
  EXPECT_EQ(query_text(path, "SELECT COUNT(*) FROM trials WHERE worker = 'host-b/2'"),
            std::to_string(50 + 10));
  EXPECT_EQ(query_text(path,
                       "SELECT COUNT(*) FROM trial_rows r WHERE NOT EXISTS (SELECT 1 FROM "
                       "provenance p WHERE p.id = r.provenance_id)"),
            "0");
}

// trial_rows has no foreign keys (their per-row checks were 15% of a stored row's CPU): the
// store refuses a batch with a trial of an unknown point, naming it, and stores nothing of it;
// deleting a point deletes its trials and counts them, as the cascade did.
TEST(TrialProvenance, PointsAreCheckedPerBatchAndTheirDeletionDeletesTheirTrials) {
  TemporaryDirectory dir;
  const std::string path = (dir.path() / "points.db").string();
  ResultStore store(path);
  const std::int64_t first = store.create_experiment(speed_sweep(3, 100, "a"), "0.1.0");
  const std::int64_t second = store.create_experiment(speed_sweep(3, 100, "b"), "0.1.0");
  std::vector<StoredTrial> batch;
  for (int trial = 0; trial < 30; ++trial) batch.push_back(make_trial(first, trial % 3, trial));
  std::vector<StoredTrial> bad = batch;
  bad.push_back(make_trial(second + 1, 0, 0));  // no such experiment
  try {
    store.insert_trials(bad);
    FAIL() << "stored a trial of an unknown experiment";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("experiment 3, point 0, trial 0"), std::string::npos)
        << error.what();
  }
  bad.back() = make_trial(first, 3, 0);  // no such point
  EXPECT_THROW(store.insert_trials(bad), std::runtime_error);
  EXPECT_EQ(query_text(path, "SELECT COUNT(*) FROM trial_rows"), "0");
  EXPECT_EQ(query_text(path, "SELECT COUNT(*) FROM provenance"), "0");

  ASSERT_EQ(store.insert_trials(batch), 30);
  for (int trial = 0; trial < 5; ++trial)
    batch[static_cast<std::size_t>(trial)].experiment_id = second;
  ASSERT_EQ(store.insert_trials(std::vector(batch.begin(), batch.begin() + 5)), 5);
  EXPECT_EQ(query_text(path, "DELETE FROM points WHERE experiment_id = 1 AND point = 1", true),
            "(no row)");
  EXPECT_EQ(query_text(path, "SELECT COUNT(*) FROM trials WHERE experiment_id = 1"), "20");
  EXPECT_EQ(store.experiment(first)->results_done, 20);
  // (With foreign keys on, as the store's connections have them, an experiment's deletion
  // deletes its points, and so their trials.)
  EXPECT_EQ(query_text(path, "DELETE FROM points WHERE experiment_id = 1", true), "(no row)");
  EXPECT_EQ(query_text(path,
                       "SELECT group_concat(experiment_id) FROM (SELECT DISTINCT "
                       "experiment_id FROM trial_rows)"),
            "2");
  EXPECT_EQ(store.experiment(second)->results_done, 5);
}

}  // namespace
}  // namespace bikeofc::storage
