// States that never contradict (issue 33 item 4) as `experiments`, `status --db` and `results`
// print them from a database the tests make with the store: an experiment left running with
// no coordinator on the database reads interrupted; a failed job whose trials a resumed run
// stored is retried, not failed; an adaptive experiment shows its rounds and what converged,
// not a share of its budget.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bikeofc/storage/database_lock.hpp"
#include "cli_process.hpp"
#include "stored_experiment.hpp"
#include "stored_thresholds.hpp"

namespace {

using bikeofc::storage::ExperimentStatus;

nlohmann::json json_of(const std::string& arguments) {
  const Output output = run_bikeofc(arguments + " --format json");
  EXPECT_EQ(output.exit_code, 0) << output.text;
  return nlohmann::json::parse(output.text);
}

TEST(ExperimentStatesOutput, LeftRunningWithNoCoordinatorItReadsInterruptedEverywhere) {
  const StoredExperiment stored;
  {
    bikeofc::storage::ResultStore store(stored.database());
    store.set_status(stored.id(), ExperimentStatus::running);  // as a killed coordinator left it
  }
  const std::string db = " --db " + stored.database();
  EXPECT_EQ(json_of("experiments" + db)[0]["status"], "interrupted");
  EXPECT_EQ(json_of("status" + db)[0]["status"], "interrupted");
  const Output table = run_bikeofc("experiments" + db);
  EXPECT_NE(table.text.find("interrupted"), std::string::npos) << table.text;
  EXPECT_EQ(table.text.find("running"), std::string::npos) << table.text;
  const Output results = run_bikeofc("results " + std::to_string(stored.id()) + db);
  EXPECT_NE(results.text.find("\": interrupted, "), std::string::npos) << results.text;
  // While a coordinator has the database open, it is what the coordinator says: running.
  const bikeofc::storage::DatabaseLock coordinator(stored.database());
  EXPECT_EQ(json_of("experiments" + db)[0]["status"], "running");
}

TEST(ExperimentStatesOutput, FailedJobsAResumedRunStoredAreRetriedNotFailed) {
  const StoredExperiment stored;  // point 3's two trials failed ("2 trials failed")
  {
    bikeofc::storage::ResultStore store(stored.database());
    std::vector<bikeofc::storage::StoredTrial> retried(2);
    for (std::int64_t trial = 0; trial < 2; ++trial) {
      retried[trial].experiment_id = stored.id();
      retried[trial].point = 3;
      retried[trial].trial = trial;
      retried[trial].result.intervals = 1000;
      retried[trial].worker = "worker-b";
      retried[trial].core_version = "0.1.0";
    }
    store.insert_trials(retried);
    store.set_status(stored.id(), ExperimentStatus::done);  // the resumed run succeeded
  }
  const std::string db = " --db " + stored.database();
  const Output results = run_bikeofc("results " + std::to_string(stored.id()) + db);
  EXPECT_NE(results.text.find(": done, 8 of 8 trials stored, 2 retried\n"), std::string::npos)
      << results.text;
  EXPECT_EQ(results.text.find("failed"), std::string::npos) << results.text;
  const Output status = run_bikeofc("status" + db);
  EXPECT_EQ(status.text.find("failed"), std::string::npos) << status.text;
  const nlohmann::json row = json_of("status" + db)[0];
  EXPECT_EQ(row["results_failed"], 0);
  EXPECT_EQ(row["results_retried"], 2);
  EXPECT_FALSE(row.contains("failed_jobs")) << row.dump();
}

TEST(ExperimentStatesOutput, AnAdaptiveExperimentShowsRoundsAndConvergenceNotABudgetShare) {
  const StoredThresholds stored;  // done: 2 of 4 thresholds converged, 2 budget spent
  const std::string db = " --db " + stored.database();
  for (const std::string command : {"experiments", "status"}) {
    const Output table = run_bikeofc(command + db);
    EXPECT_NE(table.text.find("round 5: 2/4 converged, 2 budget spent"), std::string::npos)
        << command << ":\n"
        << table.text;
    EXPECT_EQ(table.text.find('%'), std::string::npos) << command << ":\n" << table.text;
    const nlohmann::json adaptive = json_of(command + db)[0]["adaptive"];
    EXPECT_EQ(adaptive, (nlohmann::json{{"rounds", 5},
                                        {"rounds_limit", adaptive.value("rounds_limit", -1)},
                                        {"thresholds", 4},
                                        {"converged", 2},
                                        {"budget_spent", 2}}))
        << adaptive.dump();
  }
  // A sweep still shows its share done.
  const StoredExperiment sweep;
  const Output table = run_bikeofc("experiments --db " + sweep.database());
  EXPECT_NE(table.text.find("75.0%"), std::string::npos) << table.text;
}

}  // namespace
