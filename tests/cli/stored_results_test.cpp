// The read-only commands on a real database: one exit-code table (an unknown id is bad input
// to status and results alike), why jobs failed, full names, sweep axes in every trial
// output, one spelling for booleans, status JSON with ETA and workers.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_process.hpp"
#include "stored_experiment.hpp"

namespace {

std::string with_db(const std::string& arguments, const StoredExperiment& stored) {
  return arguments + " --db " + stored.database();
}

TEST(StoredResults, AnUnknownExperimentIsBadInputToStatusResultsAndPlotAlike) {
  const StoredExperiment stored;
  for (const char* command : {"status 99", "results 99", "plot 99 --out x.png"}) {
    const Output run = run_bikeofc(with_db(command, stored));
    EXPECT_EQ(run.exit_code, 2) << command << ": " << run.text;
    EXPECT_NE(run.text.find("no experiment 99"), std::string::npos) << run.text;
  }
}

TEST(StoredResults, StatusAndResultsSayWhyJobsFailed) {
  const StoredExperiment stored;
  const std::string id = std::to_string(stored.id());
  const Output status = run_bikeofc(with_db("status " + id, stored));
  EXPECT_EQ(status.exit_code, 0) << status.text;
  EXPECT_NE(status.text.find("2 trials at 1 point (point 3): worker crashed: out of memory"),
            std::string::npos)
      << status.text;
  const Output results = run_bikeofc(with_db("results " + id, stored));
  EXPECT_EQ(results.exit_code, 0) << results.text;
  EXPECT_NE(results.text.find("2 trials at 1 point (point 3): worker crashed: out of memory"),
            std::string::npos)
      << results.text;
  const Output json = run_bikeofc(with_db("status " + id + " --format json", stored));
  const auto line = nlohmann::json::parse(json.text).at(0);
  ASSERT_TRUE(line.contains("failed_jobs")) << json.text;
  EXPECT_EQ(line["failed_jobs"][0]["error"], StoredExperiment::kFailure);
  EXPECT_EQ(line["failed_jobs"][0]["point"], 3);
  EXPECT_EQ(line["failed_jobs"][0]["count"], 2);
}

TEST(StoredResults, StatusJsonHasAnEtaAndAWorkerCount) {
  const StoredExperiment stored;
  const Output json =
      run_bikeofc(with_db("status " + std::to_string(stored.id()) + " --format json", stored));
  ASSERT_EQ(json.exit_code, 0) << json.text;
  const auto line = nlohmann::json::parse(json.text).at(0);
  // From the database there is no measured rate and no worker: both null, never missing.
  ASSERT_TRUE(line.contains("eta_seconds")) << json.text;
  EXPECT_TRUE(line["eta_seconds"].is_null());
  ASSERT_TRUE(line.contains("workers")) << json.text;
  EXPECT_TRUE(line["workers"].is_null());
}

TEST(StoredResults, StatusShowsTheFullNameWrappedNotCut) {
  const StoredExperiment stored;
  const Output status = run_bikeofc(with_db("status", stored));
  ASSERT_EQ(status.exit_code, 0) << status.text;
  // The name is longer than the column: its pieces follow each other on consecutive lines.
  auto trimmed = [](std::string text) {
    text.erase(text.find_last_not_of(' ') + 1);
    return text;
  };
  std::istringstream lines(status.text);
  std::string line;
  std::getline(lines, line);  // the header
  std::getline(lines, line);
  std::string joined = trimmed(line.substr(6, 32));
  EXPECT_LT(joined.size(), std::string(StoredExperiment::kName).size()) << status.text;
  while (std::getline(lines, line) && line.rfind("      ", 0) == 0)
    joined += trimmed(line.substr(6));
  EXPECT_EQ(joined, StoredExperiment::kName) << status.text;
}

TEST(StoredResults, EveryTrialOutputHasTheSweepAxes) {
  const StoredExperiment stored;
  const std::string id = std::to_string(stored.id());
  const Output csv = run_bikeofc(with_db("results " + id + " --trials --format csv", stored));
  ASSERT_EQ(csv.exit_code, 0) << csv.text;
  EXPECT_EQ(csv.text.rfind("point,speed_fraction,noise,trial,seed,", 0), 0u) << csv.text;
  // Point 1: speed_fraction 0.9, noise 0.02 (the sweep's first axis varies slowest).
  EXPECT_NE(csv.text.find("\n1,0.9,0.02,0,"), std::string::npos) << csv.text;
  const Output json = run_bikeofc(with_db("results " + id + " --trials --format json", stored));
  ASSERT_EQ(json.exit_code, 0) << json.text;
  const auto first = nlohmann::json::parse(json.text).at(0);
  EXPECT_EQ(first.at("speed_fraction"), 0.9);
  EXPECT_EQ(first.at("noise"), 0.01);
  const Output table = run_bikeofc(with_db("results " + id + " --trials", stored));
  EXPECT_NE(table.text.find("speed_fraction"), std::string::npos) << table.text;
}

TEST(StoredResults, BooleansAreSpelledTrueOrFalseInEveryOutput) {
  const StoredExperiment stored;
  const std::string id = std::to_string(stored.id());
  const Output csv = run_bikeofc(with_db("results " + id + " --trials --format csv", stored));
  EXPECT_NE(csv.text.find(",true,"), std::string::npos) << csv.text;   // point 2 skids
  EXPECT_NE(csv.text.find(",false,"), std::string::npos) << csv.text;  // the others do not
  EXPECT_EQ(csv.text.find(",yes,"), std::string::npos) << csv.text;
  const Output json = run_bikeofc(with_db("results " + id + " --trials --format json", stored));
  const auto first = nlohmann::json::parse(json.text).at(0);
  EXPECT_EQ(first.at("skid"), false);
  const Output stability = run_bikeofc("stability --model sdp");
  EXPECT_NE(stability.text.find("stable: true"), std::string::npos) << stability.text;
}

}  // namespace
