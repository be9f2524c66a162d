// "store": "summary" end to end with the real binaries (issue 31): the shipped specs' trials
// experiments run as rows and as summary blocks give the same `results` and `compare`
// (counts exact, means and sds within 1e-12 relative); a run's stored blocks are, bit for
// bit, the summary of the trials a rows run stores; and a storm of SIGKILLs loses no block
// and stores none twice.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bikeofc/core/trial_summary.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using std::chrono::seconds;

// Shipped specs whose trials experiments cover the models, controllers, delays, the PD rider,
// the bikebot's balance metric and common random numbers (paired comparisons), at 70 trials
// a point (a whole block and a partial one) and 10 s trials, in one document each mode.
const char* const kSpecs[] = {"quick.json", "noise-sweep.json", "delays/pd-rider-trials.json",
                              "bikebot/riders.json", "paired/crn-variance.json"};

nlohmann::json shipped_experiments(const std::string& store) {
  nlohmann::json experiments = nlohmann::json::array();
  for (const char* file : kSpecs) {
    std::ifstream in(std::string(BIKEOFC_TEST_SCHEMAS) + "/examples/" + file);
    EXPECT_TRUE(in) << file;
    const nlohmann::json spec = nlohmann::json::parse(in);
    const nlohmann::json listed =
        spec.contains("experiments") ? spec["experiments"] : nlohmann::json::array({spec});
    for (nlohmann::json experiment : listed) {
      if (experiment.value("kind", "trials") != "trials") continue;
      experiment["trials"] = 70;
      experiment["duration"] = std::min(experiment.value("duration", 60.0), 10.0);
      experiment["store"] = store;
      experiments.push_back(std::move(experiment));
    }
  }
  return {{"experiments", experiments}};
}

void expect_same_value(const nlohmann::json& summary, const nlohmann::json& rows,
                       const std::string& where) {
  if (rows.is_number_float() || summary.is_number_float()) {
    ASSERT_TRUE(summary.is_number()) << where << ": " << summary;
    const double a = summary.get<double>(), b = rows.get<double>();
    EXPECT_NEAR(a, b, 1e-12 * std::abs(b)) << where;
  } else if (rows.is_object()) {
    ASSERT_TRUE(summary.is_object()) << where;
    EXPECT_EQ(summary.size(), rows.size()) << where;
    for (const auto& [key, value] : rows.items()) {
      ASSERT_TRUE(summary.contains(key)) << where << "/" << key;
      expect_same_value(summary[key], value, where + "/" + key);
    }
  } else if (rows.is_array()) {
    ASSERT_EQ(summary.size(), rows.size()) << where;
    for (std::size_t i = 0; i < rows.size(); ++i)
      expect_same_value(summary[i], rows[i], where + "/" + std::to_string(i));
  } else {
    EXPECT_EQ(summary, rows) << where;  // counts, flags, names, nulls: exactly
  }
}

nlohmann::json json_of(RunnerHarness& harness, const std::vector<std::string>& args) {
  const CommandResult result = harness.run_cli(args);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return nlohmann::json::parse(result.output);
}

TEST(SummaryStore, GivesTheResultsAndComparisonsOfTrialRowsOnTheShippedSpecs) {
  RunnerHarness harness;
  const std::string rows_db = harness.file("rows.db").string();
  const std::string blocks_db = harness.file("blocks.db").string();
  const auto rows_spec = shipped_experiments("trials");
  const std::size_t experiments = rows_spec["experiments"].size();
  ASSERT_GE(experiments, 5u);
  for (const auto& [store, database] : {std::pair{"trials", rows_db}, {"summary", blocks_db}}) {
    const std::string spec =
        harness.write_file(std::string(store) + ".json", shipped_experiments(store).dump());
    const CommandResult run =
        harness.run_cli({"run", spec, "--db", database, "--workers", "2", "--domain",
                         std::to_string(harness.domain()), "--quiet"},
                        {}, seconds(280));
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  storage::ResultStore rows_store(rows_db, storage::OpenMode::read_only);
  storage::ResultStore blocks_store(blocks_db, storage::OpenMode::read_only);
  std::int64_t paired = 0;
  for (std::int64_t id = 1; id <= static_cast<std::int64_t>(experiments); ++id) {
    SCOPED_TRACE("experiment " + std::to_string(id));
    const std::string text = std::to_string(id);
    // What `results` reports: counts exact, means and sds within 1e-12.
    expect_same_value(json_of(harness, {"results", text, "--db", blocks_db, "--format", "json"}),
                      json_of(harness, {"results", text, "--db", rows_db, "--format", "json"}),
                      "results " + text);
    // The stored blocks are the summary of the rows run's trials, bit for bit.
    const auto trials = rows_store.trials(id);
    const auto blocks = blocks_store.trial_blocks(id);
    std::size_t next = 0;
    for (std::size_t begin = 0; begin < trials.size();) {
      std::size_t end = begin;
      std::vector<core::TrialResult> results;
      while (end < trials.size() && trials[end].point == trials[begin].point)
        results.push_back(trials[end++].result);
      const std::vector<double> no_time(results.size(), 0.0);
      for (core::TrialBlockSummary expected : core::summarize_trials(0, results, no_time)) {
        ASSERT_LT(next, blocks.size());
        core::TrialBlockSummary stored = blocks[next].block;
        EXPECT_EQ(blocks[next].point, trials[begin].point);
        stored.run_seconds = 0.0;  // the one field that differs between runs
        EXPECT_EQ(stored, expected)
            << "point " << trials[begin].point << " block at " << expected.first_trial;
        ++next;
      }
      begin = end;
    }
    EXPECT_EQ(next, blocks.size());
    // `compare` of the first two points: the skid comparison exact (paired under common
    // random numbers, from the bitmaps), the measures' Welch interval within 1e-12 (paired
    // t needs per-trial values, which a summary does not keep).
    const auto compared = [&](const std::string& database) {
      return json_of(harness,
                     {"compare", text + ":0", text + ":1", "--db", database, "--format", "json"});
    };
    const nlohmann::json by_blocks = compared(blocks_db), by_rows = compared(rows_db);
    const std::string where = "compare " + text + ":0 " + text + ":1";
    if (!by_rows.at("paired").get<bool>()) {
      expect_same_value(by_blocks, by_rows, where);
    } else {
      ++paired;
      for (const char* key :
           {"paired", "trials_a", "trials_b", "skids_a", "skids_b", "skid_difference",
            "skid_difference_low", "skid_difference_high", "skid_method", "discordant_a_only",
            "discordant_b_only", "mcnemar_exact_p"}) {
        expect_same_value(by_blocks.at(key), by_rows.at(key), where + " " + key);
      }
      EXPECT_EQ(by_blocks.at("mean_method"),
                "Welch t (a summary keeps no per-trial values to pair)")
          << where;
    }
  }
  EXPECT_GT(paired, 0) << "a common-random-numbers spec among them";
  // Per-trial rows are refused, saying why.
  const CommandResult trials = harness.run_cli({"results", "1", "--trials", "--db", blocks_db});
  EXPECT_EQ(trials.exit_code, 2);
  EXPECT_NE(trials.output.find("stores summaries"), std::string::npos) << trials.output;
}

std::vector<storage::StoredTrialBlock> stored_blocks(const std::string& database) {
  storage::ResultStore store(database, storage::OpenMode::read_only);
  auto blocks = store.trial_blocks(1);
  for (auto& row : blocks) {
    row.block.run_seconds = 0.0;  // differ between runs, as the worker names do
    row.worker.clear();
  }
  return blocks;
}

TEST(SummaryStore, AStormOfKillsLosesNoBlockAndStoresNoneTwice) {
  RunnerHarness harness;
  const int points = 4, trials = 1500;
  nlohmann::json document = nlohmann::json::parse(sweep_spec("storm", trials, points, 64));
  document["store"] = "summary";
  const std::string spec = harness.write_file("spec.json", document.dump(2));
  const std::string database = harness.file("sweep.db").string();
  storm_of_kills(harness, spec, database, points * trials, {"BIKEOFC_TESTING_TRIAL_SLEEP_US=4000"},
                 2718);
  if (HasFatalFailure()) return;
  ASSERT_TRUE(wait_until([&] { return has_status(database, 1, "done"); }, seconds(150)));
  const auto blocks = stored_blocks(database);
  // The primary key holds each block at most once; every one is there.
  EXPECT_EQ(blocks.size(), static_cast<std::size_t>(points * ((trials + 63) / 64)));
  EXPECT_EQ(read_experiment(database, 1)->results_done, points * trials);
  // And they are the undisturbed run's blocks.
  const std::string reference = harness.file("reference.db").string();
  const CommandResult run =
      harness.run_cli({"run", spec, "--db", reference, "--workers", "2", "--domain",
                       std::to_string(harness.other_domain()), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto undisturbed = stored_blocks(reference);
  ASSERT_EQ(blocks.size(), undisturbed.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    EXPECT_EQ(blocks[i].point, undisturbed[i].point);
    EXPECT_EQ(blocks[i].block, undisturbed[i].block) << "block " << i;
  }
}

}  // namespace
}  // namespace bikeofc::testing
