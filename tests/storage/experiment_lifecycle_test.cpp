// An experiment's life in the store: accepted in bounded transactions (accepting, then
// queued), a status with its reason, found again by its spec hash for resuming, and its
// stored keys read a range of points at a time.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bikeofc/storage/result_store.hpp"
#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

using testing_support::make_trial;
using testing_support::query_text;
using testing_support::speed_sweep;

class ExperimentLifecycleTest : public testing::Test {
 protected:
  testing_support::TemporaryDirectory directory_;
  std::string path_ = (directory_.path() / "results.db").string();
};

TEST_F(ExperimentLifecycleTest, StatusMessageIsStoredWithTheStatusAndReplacedByTheNext) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(), "0.1.0");
  store.set_status(id, ExperimentStatus::failed, "the disk holding /x/results.db is full");
  EXPECT_EQ(store.experiment(id)->status, ExperimentStatus::failed);
  EXPECT_EQ(store.experiment(id)->status_message, "the disk holding /x/results.db is full");
  store.set_status(id, ExperimentStatus::running);
  EXPECT_EQ(store.experiment(id)->status_message, "");
  EXPECT_EQ(query_text(path_, "SELECT status || '|' || status_message FROM experiment_progress"),
            "running|");
}

TEST_F(ExperimentLifecycleTest, LargeExperimentIsStoredInBoundedTransactionsThenQueued) {
  ResultStore store(path_);
  const auto spec = speed_sweep(5000, 1);
  std::vector<std::int64_t> reported;
  std::vector<std::string> status_meanwhile;
  const auto id =
      store.create_experiment(spec, "0.1.0", [&](std::int64_t stored, std::int64_t total) {
        EXPECT_EQ(total, 5000);
        reported.push_back(stored);
        // Each transaction is committed when reported: another connection sees the points.
        EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM points"), std::to_string(stored));
        status_meanwhile.push_back(query_text(path_, "SELECT status FROM experiments"));
        return true;
      });
  EXPECT_EQ(reported,
            (std::vector<std::int64_t>{kPointsPerTransaction, 2 * kPointsPerTransaction, 5000}));
  EXPECT_EQ(status_meanwhile, (std::vector<std::string>{"accepting", "accepting", "accepting"}));
  EXPECT_EQ(store.experiment(id)->status, ExperimentStatus::queued);
  EXPECT_EQ(store.point_summaries(id).size(), 5000u);
}

TEST_F(ExperimentLifecycleTest, AnotherConnectionStoresTrialsWhileALargeExperimentIsAccepted) {
  ResultStore store(path_);
  const auto running = store.create_experiment(speed_sweep(3, 100), "0.1.0");
  ResultStore other(path_);
  std::int64_t stored_meanwhile = 0;
  store.create_experiment(
      speed_sweep(3 * kPointsPerTransaction, 1), "0.1.0", [&](std::int64_t, std::int64_t) {
        // Between two transactions of points the write lock is free (no busy wait needed).
        stored_meanwhile +=
            other.insert_trials(std::vector{make_trial(running, 0, stored_meanwhile)});
        return true;
      });
  EXPECT_EQ(stored_meanwhile, 3);
}

TEST_F(ExperimentLifecycleTest, StoppedCreationRemovesWhatItStored) {
  ResultStore store(path_);
  const auto spec = speed_sweep(5000, 1);
  EXPECT_THROW(
      store.create_experiment(spec, "0.1.0", [](std::int64_t, std::int64_t) { return false; }),
      ExperimentCreationStopped);
  EXPECT_TRUE(store.experiments().empty());
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM points"), "0");
}

TEST_F(ExperimentLifecycleTest, ExperimentLeftAcceptingIsDiscardedWithItsPointsAndNeverResumed) {
  const auto spec = speed_sweep(2500, 1, "crashed");
  std::int64_t kept = 0;
  {
    ResultStore store(path_);
    kept = store.create_experiment(speed_sweep(3, 10, "kept"), "0.1.0");
  }
  // A process that dies after its first transaction of points: the experiment stays accepting.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ResultStore doomed(path_);
    doomed.create_experiment(spec, "0.1.0", [](std::int64_t, std::int64_t) -> bool { _exit(0); });
    _exit(1);
  }
  int wait_status = 0;
  ASSERT_EQ(waitpid(child, &wait_status, 0), child);
  ASSERT_TRUE(WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0);
  ResultStore store(path_);
  ASSERT_EQ(store.experiments().size(), 2u);
  const std::int64_t crashed = store.experiments().back().id;
  EXPECT_EQ(store.experiment(crashed)->status, ExperimentStatus::accepting);
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM points"),
            std::to_string(3 + kPointsPerTransaction));
  EXPECT_FALSE(store.unfinished_experiment_with_hash(spec.hash, "0.1.0").has_value());
  EXPECT_EQ(store.discard_accepting(), 1);
  EXPECT_FALSE(store.experiment(crashed).has_value());
  EXPECT_TRUE(store.experiment(kept).has_value());
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM points"), "3");
  EXPECT_EQ(store.discard_accepting(), 0);
}

TEST_F(ExperimentLifecycleTest, UnfinishedExperimentWithHashIsTheNewestResumableOne) {
  ResultStore store(path_);
  const auto spec = speed_sweep(3, 10, "same");
  EXPECT_FALSE(store.unfinished_experiment_with_hash(spec.hash, "0.1.0").has_value());
  const auto first = store.create_experiment(spec, "0.1.0");
  const auto second = store.create_experiment(spec, "0.1.0");
  const auto other_core = store.create_experiment(spec, "0.2.0");
  store.create_experiment(speed_sweep(4, 10, "other"), "0.1.0");
  EXPECT_EQ(store.unfinished_experiment_with_hash(spec.hash, "0.1.0")->id, second);
  EXPECT_EQ(store.unfinished_experiment_with_hash(spec.hash, "0.2.0")->id, other_core);

  store.set_status(second, ExperimentStatus::done);
  EXPECT_EQ(store.unfinished_experiment_with_hash(spec.hash, "0.1.0")->id, first);
  store.set_status(first, ExperimentStatus::running);
  EXPECT_EQ(store.unfinished_experiment_with_hash(spec.hash, "0.1.0")->id, first);
  store.set_status(first, ExperimentStatus::failed, "disk full");
  EXPECT_EQ(store.unfinished_experiment_with_hash(spec.hash, "0.1.0")->id, first);
  store.set_status(first, ExperimentStatus::cancelled);
  EXPECT_FALSE(store.unfinished_experiment_with_hash(spec.hash, "0.1.0").has_value());
}

TEST_F(ExperimentLifecycleTest, StoredTrialKeysOfARangeHoldOnlyThosePoints) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(5, 3), "0.1.0");
  std::vector<StoredTrial> batch;
  for (std::int64_t point = 0; point < 5; ++point) {
    for (std::int64_t trial = 0; trial < 3; trial += 2)
      batch.push_back(make_trial(id, point, trial));
  }
  ASSERT_EQ(store.insert_trials(batch), 10);
  using Keys = std::vector<std::pair<std::int64_t, std::int64_t>>;
  EXPECT_EQ(store.stored_trial_keys(id, 1, 3), (Keys{{1, 0}, {1, 2}, {2, 0}, {2, 2}}));
  EXPECT_EQ(store.stored_trial_keys(id, 4, 100), (Keys{{4, 0}, {4, 2}}));
  EXPECT_TRUE(store.stored_trial_keys(id, 5, 9).empty());
  Keys all;
  for (std::int64_t begin = 0; begin < 5; begin += 2) {
    const auto part = store.stored_trial_keys(id, begin, begin + 2);
    all.insert(all.end(), part.begin(), part.end());
  }
  EXPECT_EQ(all, store.stored_trial_keys(id));
}

TEST_F(ExperimentLifecycleTest, TrialsDoneCountsRowsStoredNotRowsReceived) {
  ResultStore store(path_);
  const auto id = store.create_experiment(speed_sweep(3, 10), "0.1.0");
  EXPECT_EQ(store.insert_trials(std::vector{make_trial(id, 0, 0), make_trial(id, 0, 1)}), 2);
  EXPECT_EQ(store.insert_trials(
                std::vector{make_trial(id, 0, 1), make_trial(id, 0, 2), make_trial(id, 0, 2)}),
            1);
  EXPECT_THROW(store.insert_trials(std::vector{make_trial(id, 1, 0), make_trial(id, 9, 0)}),
               std::runtime_error);
  EXPECT_EQ(store.experiment(id)->results_done, 3);
  EXPECT_EQ(query_text(path_, "SELECT COUNT(*) FROM trials"), "3");
}

}  // namespace
}  // namespace bikeofc::storage
