// `bikeofc check SPEC`: what a spec asks for without running it (points, trials, axes, kind,
// limits, an estimated run time), bad specs refused as `run` refuses them, and "$schema"
// accepted and ignored (the same experiment, by its hash, with it or without).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_process.hpp"
#include "stored_experiment.hpp"

namespace {

std::string write(const StoredExperiment& directory, const std::string& name,
                  const nlohmann::json& spec) {
  const std::string path = directory.file(name).string();
  std::ofstream(path) << spec.dump(2);
  return path;
}

// 3 speed fractions x 4 noise levels, 5 trials each: 12 points, 60 trials.
nlohmann::json grid_spec() {
  return {{"name", "grid"},
          {"model", "sdp"},
          {"trials", 5},
          {"duration", 2},
          {"sweep",
           nlohmann::json::array({nlohmann::json{{"speed_fraction", {0.9, 1.0, 1.1}}},
                                  nlohmann::json{{"noise", {{"linspace", {0.01, 0.04, 4}}}}}})}};
}

TEST(CheckCommand, CountsPointsTrialsAndAxesAndEstimatesTheRunTime) {
  const StoredExperiment directory;
  const std::string spec = write(directory, "grid.json", grid_spec());
  const Output json = run_bikeofc("check " + spec + " --workers 4 --format json");
  ASSERT_EQ(json.exit_code, 0) << json.text;
  const nlohmann::json rows = nlohmann::json::parse(json.text);
  ASSERT_EQ(rows.size(), 1u);
  const nlohmann::json& row = rows[0];
  EXPECT_EQ(row.at("kind"), "trials");
  EXPECT_EQ(row.at("points"), 12);
  EXPECT_EQ(row.at("trials_per_point"), 5);
  EXPECT_EQ(row.at("results_total"), 60);
  EXPECT_EQ(row.at("axes").size(), 2u);
  EXPECT_EQ(row.at("axes")[0].at("name"), "speed_fraction");
  EXPECT_EQ(row.at("axes")[0].at("values"), 3);
  EXPECT_EQ(row.at("axes")[1].at("values"), 4);
  EXPECT_DOUBLE_EQ(row.at("axes")[1].at("low").get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(row.at("axes")[1].at("high").get<double>(), 0.04);
  for (const auto& limit : row.at("limits")) EXPECT_TRUE(limit.at("within").get<bool>()) << limit;
  const auto& estimate = row.at("estimate");
  EXPECT_GT(estimate.at("seconds_per_result").get<double>(), 0.0);
  // The total is the per-trial time times the trials, over the workers.
  EXPECT_NEAR(estimate.at("seconds").get<double>(),
              estimate.at("seconds_per_result").get<double>() * 60 / 4, 1e-9);
  const Output table = run_bikeofc("check " + spec + " --no-estimate");
  ASSERT_EQ(table.exit_code, 0) << table.text;
  EXPECT_NE(table.text.find("12 points x 5 trials = 60 trials"), std::string::npos) << table.text;
  EXPECT_NE(table.text.find("axis noise: 4 values from 0.01 to 0.04"), std::string::npos)
      << table.text;
  EXPECT_EQ(table.text.find("estimated run time"), std::string::npos) << table.text;
}

TEST(CheckCommand, RefusesABadSpecNamingTheField) {
  const StoredExperiment directory;
  nlohmann::json spec = grid_spec();
  spec["trials"] = 0;
  const Output out = run_bikeofc("check " + write(directory, "bad.json", spec));
  EXPECT_EQ(out.exit_code, 2) << out.text;
  EXPECT_NE(out.text.find("/trials"), std::string::npos) << out.text;
}

TEST(CheckCommand, SchemaIsAcceptedAndIgnored) {
  const StoredExperiment directory;
  nlohmann::json spec = grid_spec();
  const auto hash_of = [&](const std::string& name, const nlohmann::json& document) {
    const Output out =
        run_bikeofc("check " + write(directory, name, document) + " --no-estimate --json");
    EXPECT_EQ(out.exit_code, 0) << out.text;
    return nlohmann::json::parse(out.text).at(0).at("spec_hash").get<std::string>();
  };
  const std::string plain = hash_of("plain.json", spec);
  spec["$schema"] = "../schemas/experiment.schema.json";
  EXPECT_EQ(hash_of("with-schema.json", spec), plain);
  const nlohmann::json file{{"$schema", "schemas/experiment.schema.json"},
                            {"experiments", nlohmann::json::array({grid_spec()})}};
  EXPECT_EQ(hash_of("file.json", file), plain);
  spec["$schema"] = 7;
  const Output bad = run_bikeofc("check " + write(directory, "bad-schema.json", spec));
  EXPECT_EQ(bad.exit_code, 2) << bad.text;
  EXPECT_NE(bad.text.find("$schema = 7: must be a string"), std::string::npos) << bad.text;
}

TEST(CheckCommand, AnAdaptiveExperimentsTotalIsABudget) {
  const StoredExperiment directory;
  const nlohmann::json spec{{"name", "window"},
                            {"kind", "threshold"},
                            {"model", "sdp"},
                            {"threshold",
                             {{"stimulus", "speed_fraction"},
                              {"range", {0.9, 1.1}},
                              {"levels", 11},
                              {"target", 0.5},
                              {"trial_budget", 64}}}};
  const Output out = run_bikeofc("check " + write(directory, "window.json", spec) +
                                 " --no-estimate --format jsonl");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  const nlohmann::json row = nlohmann::json::parse(out.text);
  EXPECT_EQ(row.at("kind"), "threshold");
  EXPECT_TRUE(row.at("results_total_is_a_budget").get<bool>());
  EXPECT_EQ(row.at("results_total"), 64);
}

}  // namespace
