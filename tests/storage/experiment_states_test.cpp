// States that never contradict (issue 33 item 4), as the store reports them: a failed job
// whose results a resumed run stored since is no failure of the experiment; an experiment
// stored running while no coordinator has the database open reads interrupted; the same spec
// is found by its hash whatever its status; a threshold or boundary experiment's progress is
// its rounds and what converged, not a share of its budget.

#include <gtest/gtest.h>

#include "bikeofc/storage/database_lock.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "storage_test_support.hpp"
#include "stored_thresholds.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::make_trial;
using testing_support::speed_sweep;
using testing_support::TemporaryDirectory;

TEST(ExperimentStates, AFailedJobWhoseTrialsAResumedRunStoredIsRetriedNotFailed) {
  TemporaryDirectory directory;
  const std::string path = (directory.path() / "r.db").string();
  ResultStore store(path);
  const std::int64_t id = store.create_experiment(speed_sweep(3, 4), "0.1.0");
  // Points 0 and 2 stored; trials 0-3 of point 1 failed in two jobs of two.
  std::vector<StoredTrial> stored;
  for (const std::int64_t point : {0, 2})
    for (std::int64_t trial = 0; trial < 4; ++trial) stored.push_back(make_trial(id, point, trial));
  store.insert_trials(stored);
  store.record_failed_job(id, 1, 0, 2, "worker crashed");
  store.record_failed_job(id, 1, 2, 2, "worker crashed");
  store.set_status(id, ExperimentStatus::failed);
  EXPECT_EQ(store.experiment(id)->results_failed, 4);
  EXPECT_EQ(store.experiment(id)->results_retried, 0);
  EXPECT_EQ(store.failed_jobs(id).size(), 2u);

  // The resumed run stores the first job's trials, then the second's.
  store.insert_trials(std::vector{make_trial(id, 1, 0), make_trial(id, 1, 1)});
  auto row = store.experiment(id);
  EXPECT_EQ(row->results_failed, 2);
  EXPECT_EQ(row->results_retried, 2);
  ASSERT_EQ(store.failed_jobs(id).size(), 1u);
  EXPECT_EQ(store.failed_jobs(id)[0].first_trial, 2);

  store.insert_trials(std::vector{make_trial(id, 1, 2), make_trial(id, 1, 3)});
  store.set_status(id, ExperimentStatus::done);
  row = ResultStore(path, OpenMode::read_only).experiment(id);
  EXPECT_EQ(row->status, ExperimentStatus::done);
  EXPECT_EQ(row->results_done, row->results_total);
  EXPECT_EQ(row->results_failed, 0) << "done, 12 of 12 stored, and 4 failed?";
  EXPECT_EQ(row->results_retried, 4);
  EXPECT_TRUE(store.failed_jobs(id).empty());
  const nlohmann::json progress = progress_json(*row);
  EXPECT_EQ(progress[progress_key::results_failed], 0);
  EXPECT_EQ(progress[progress_key::results_retried], 4);
  // The history stays in the table.
  EXPECT_EQ(testing_support::query_text(path, "SELECT COUNT(*) FROM failed_jobs"), "2");
}

TEST(ExperimentStates, AFailedAnalysisStoredLaterIsRetriedNotFailed) {
  TemporaryDirectory directory;
  ResultStore store((directory.path() / "s.db").string());
  const auto map =
      spec::parse_experiment({{"name", "map"},
                              {"kind", "stability"},
                              {"model", "sdp"},
                              {"parameters", {{"controller", "pd_delay"}, {"subject", "A"}}},
                              {"sweep", {{"kb1", {0, 10}}}}});
  const std::int64_t id = store.create_experiment(map, "0.1.0");
  store.record_failed_job(id, 1, 0, 1, "worker crashed");
  EXPECT_EQ(store.experiment(id)->results_failed, 1);
  StoredStability analysis;
  analysis.experiment_id = id;
  analysis.point = 1;
  analysis.stability.sampled = {0.5, true, 0, 0, 0.01, 8};
  analysis.worker = "w";
  analysis.core_version = "0.1.0";
  store.insert_stability(std::vector{analysis});
  EXPECT_EQ(store.experiment(id)->results_failed, 0);
  EXPECT_EQ(store.experiment(id)->results_retried, 1);
  EXPECT_TRUE(store.failed_jobs(id).empty());
}

TEST(ExperimentStates, RunningWithNoCoordinatorOnTheDatabaseReadsInterrupted) {
  TemporaryDirectory directory;
  const std::string path = (directory.path() / "i.db").string();
  ResultStore store(path);
  const std::int64_t running = store.create_experiment(speed_sweep(2, 2, "running"), "0.1.0");
  store.create_experiment(speed_sweep(2, 2, "queued"), "0.1.0");
  const std::int64_t resumed = store.create_experiment(speed_sweep(2, 2, "resumed"), "0.1.0");
  const std::int64_t done = store.create_experiment(speed_sweep(2, 2, "done"), "0.1.0");
  store.set_status(running, ExperimentStatus::running);
  store.insert_trials(std::vector{make_trial(resumed, 0, 0)});  // queued again by a resume
  store.set_status(done, ExperimentStatus::done);
  EXPECT_THROW(store.set_status(running, ExperimentStatus::interrupted), std::logic_error);

  const auto statuses = [&] {
    std::vector<ExperimentStatus> seen;
    for (const auto& row : ResultStore(path, OpenMode::read_only).reported_experiments())
      seen.push_back(row.status);
    return seen;
  };
  // Nothing runs them: the run was stopped, or its coordinator killed.
  EXPECT_EQ(DatabaseLock::held(path), false);
  EXPECT_EQ(statuses(), (std::vector{ExperimentStatus::interrupted, ExperimentStatus::queued,
                                     ExperimentStatus::interrupted, ExperimentStatus::done}));
  EXPECT_EQ(progress_json(*store.reported_experiment(running))[progress_key::status],
            "interrupted");
  // The stored status is what the coordinator resumes from.
  EXPECT_EQ(store.experiment(running)->status, ExperimentStatus::running);
  {
    const DatabaseLock coordinator(path);
    EXPECT_EQ(DatabaseLock::held(path), true);
    EXPECT_EQ(statuses(), (std::vector{ExperimentStatus::running, ExperimentStatus::queued,
                                       ExperimentStatus::queued, ExperimentStatus::done}));
  }
  EXPECT_EQ(DatabaseLock::held(path), false);  // the kernel released it with the descriptor
  EXPECT_EQ(statuses().front(), ExperimentStatus::interrupted);
  EXPECT_TRUE(is_resumable(ExperimentStatus::interrupted));
  EXPECT_FALSE(is_finished(ExperimentStatus::interrupted));
  EXPECT_EQ(experiment_status_from_string("interrupted"), ExperimentStatus::interrupted);
}

TEST(ExperimentStates, TheSameSpecIsItsNewestExperimentOfTheHashAndCoreVersion) {
  TemporaryDirectory directory;
  ResultStore store((directory.path() / "h.db").string());
  const spec::ExperimentSpec spec = speed_sweep(2, 2);
  EXPECT_FALSE(store.latest_experiment_with_hash(spec.hash, "0.1.0"));
  const std::int64_t first = store.create_experiment(spec, "0.1.0");
  store.set_status(first, ExperimentStatus::failed);
  const std::int64_t second = store.create_experiment(spec, "0.1.0");
  store.set_status(second, ExperimentStatus::done);
  store.create_experiment(spec, "0.2.0");
  store.create_experiment(speed_sweep(3, 2), "0.1.0");
  ASSERT_TRUE(store.latest_experiment_with_hash(spec.hash, "0.1.0"));
  EXPECT_EQ(store.latest_experiment_with_hash(spec.hash, "0.1.0")->id, second);
  // "$schema" is not part of the spec, or of its hash.
  nlohmann::json with_schema = spec.document;
  with_schema["$schema"] = "schemas/experiment.schema.json";
  EXPECT_EQ(spec::parse_experiment(with_schema).hash, spec.hash);
}

TEST(ExperimentStates, AThresholdExperimentReportsRoundsAndConvergence) {
  const StoredThresholds stored;  // four thresholds: lower edges converged, upper budget_spent
  ResultStore store(stored.database(), OpenMode::read_only);
  const auto row = store.experiment(stored.id());
  ASSERT_TRUE(row->adaptive);
  EXPECT_EQ(row->adaptive->targets, 4);
  EXPECT_EQ(row->adaptive->settled, 2);
  EXPECT_EQ(row->adaptive->budget_spent, 2);
  EXPECT_EQ(row->adaptive->rounds, 5);  // the most of any threshold
  const auto& threshold = std::get<spec::ThresholdComputation>(row->computation);
  EXPECT_EQ(row->adaptive->rounds_limit,
            (threshold.trial_budget + threshold.round_size - 1) / threshold.round_size);
  const nlohmann::json adaptive = progress_json(*row)[progress_key::adaptive];
  EXPECT_EQ(adaptive["thresholds"], 4);
  EXPECT_EQ(adaptive["converged"], 2);
  EXPECT_EQ(adaptive["budget_spent"], 2);
}

TEST(ExperimentStates, ABoundaryExperimentReportsItsLevelAndTracedBoundaries) {
  TemporaryDirectory directory;
  ResultStore store((directory.path() / "b.db").string());
  const auto plane =
      spec::parse_experiment({{"name", "plane"},
                              {"kind", "boundary"},
                              {"model", "sdp"},
                              {"parameters", {{"controller", "pd_delay"}, {"subject", "A"}}},
                              {"sweep", {{"tau3", {0.2, 0.3}}}},
                              {"boundary",
                               {{"x", {{"parameter", "kb1"}, {"range", {0, 30}}}},
                                {"y", {{"parameter", "kb2"}, {"range", {0, 10}}}},
                                {"coarse_points", 3},
                                {"levels", 2}}}});
  const std::int64_t id = store.create_experiment(plane, "0.1.0");
  EXPECT_EQ(store.experiment(id)->adaptive,
            (AdaptiveProgress{.rounds = 0, .rounds_limit = 3, .targets = 2}));
  StoredBoundary traced;
  traced.experiment_id = id;
  traced.grid_point = 0;
  traced.values = {{"tau3", 0.2}};
  traced.status = "done";
  traced.level = 3;  // past its last level (2): complete
  traced.evaluations = 12;
  traced.lattice_points = 9;
  StoredBoundary tracing = traced;
  tracing.grid_point = 1;
  tracing.values = {{"tau3", 0.3}};
  tracing.status = "tracing";
  tracing.level = 1;
  store.store_boundaries(std::vector{traced, tracing});
  const auto row = store.experiment(id);
  EXPECT_EQ(row->adaptive,
            (AdaptiveProgress{.rounds = 3, .rounds_limit = 3, .targets = 2, .settled = 1}));
  const nlohmann::json adaptive = progress_json(*row)[progress_key::adaptive];
  EXPECT_EQ(adaptive,
            (nlohmann::json{{"levels_done", 3}, {"levels", 3}, {"boundaries", 2}, {"traced", 1}}));
}

TEST(ExperimentStates, ASweepHasNoAdaptiveProgress) {
  TemporaryDirectory directory;
  ResultStore store((directory.path() / "p.db").string());
  const std::int64_t id = store.create_experiment(speed_sweep(2, 2), "0.1.0");
  EXPECT_FALSE(store.experiment(id)->adaptive);
  EXPECT_FALSE(progress_json(*store.experiment(id)).contains(progress_key::adaptive));
}

}  // namespace
}  // namespace bikeofc::storage
