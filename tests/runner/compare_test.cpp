// Common random numbers through the runner, and `bikeofc compare` on what it stored: trial k of
// two points with the same parameters is stored bit-identical under "random_numbers":
// "common", the comparison of such points is paired (and exactly zero), and points of an
// independent experiment are compared as independent samples, saying so.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

// Three points: speed_fraction 1, 1 (the same parameters) and 0.9, 30 trials of 5 s each.
nlohmann::json experiment(const std::string& name, const std::string& random_numbers) {
  return {{"name", name},
          {"model", "sdp"},
          {"trials", 30},
          {"duration", 5},
          {"seed", 11},
          {"random_numbers", random_numbers},
          {"parameters", {{"noise", 0.1}}},
          {"sweep", {{"speed_fraction", {1.0, 1.0, 0.9}}}}};
}

nlohmann::json compare_json(RunnerHarness& harness, const std::string& database,
                            const std::string& a, const std::string& b) {
  const CommandResult result =
      harness.run_cli({"compare", a, b, "--db", database, "--format", "json"});
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return nlohmann::json::parse(result.output);
}

TEST(CommonRandomNumbers, PairTrialsAcrossPointsAndCompareSaysHow) {
  RunnerHarness harness;
  const nlohmann::json spec = {
      {"experiments", {experiment("common", "common"), experiment("independent", "independent")}}};
  const std::string spec_file = harness.write_file("crn.json", spec.dump());
  const std::string database = harness.file("crn.db").string();
  const CommandResult run =
      harness.run_cli({"run", spec_file, "--db", database, "--workers", "2", "--quiet", "--domain",
                       std::to_string(harness.domain())});
  ASSERT_EQ(run.exit_code, 0) << run.output;

  // Trial k of points 0 and 1 (the same parameters) is the same trial, bit for bit.
  const std::vector<TrialRow> common = trial_rows(database, 1);
  ASSERT_EQ(common.size(), 90u);
  for (int k = 0; k < 30; ++k) {
    EXPECT_EQ(common[k].result.rms_cog_lean, common[30 + k].result.rms_cog_lean) << k;
    EXPECT_EQ(common[k].result.skid, common[30 + k].result.skid) << k;
    EXPECT_EQ(common[k].result.intervals, common[30 + k].result.intervals) << k;
  }
  const std::vector<TrialRow> independent = trial_rows(database, 2);
  ASSERT_EQ(independent.size(), 90u);
  EXPECT_NE(independent[0].result.rms_cog_lean, independent[30].result.rms_cog_lean);

  const nlohmann::json same = compare_json(harness, database, "1:0", "1:1");
  EXPECT_TRUE(same["paired"].get<bool>()) << same.dump();
  EXPECT_EQ(same["skid_difference"], 0.0);
  EXPECT_EQ(same["discordant_a_only"], 0);
  EXPECT_EQ(same["discordant_b_only"], 0);
  EXPECT_EQ(same["rms_cog_lean_difference"], 0.0);
  EXPECT_EQ(same["rms_cog_lean_difference_low"], 0.0);
  EXPECT_EQ(same["rms_cog_lean_difference_high"], 0.0);

  const nlohmann::json paired = compare_json(harness, database, "1:0", "1:2");
  EXPECT_TRUE(paired["paired"].get<bool>());
  const nlohmann::json unpaired = compare_json(harness, database, "2:0", "2:2");
  EXPECT_FALSE(unpaired["paired"].get<bool>());
  EXPECT_NE(unpaired["unpaired_because"].get<std::string>().find("random_numbers"),
            std::string::npos);
  EXPECT_EQ(unpaired["skid_method"], "Newcombe unpaired hybrid score");

  const CommandResult bad = harness.run_cli({"compare", "1", "1:2", "--db", database});
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("EXPERIMENT:POINT"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace bikeofc::testing
