// Common random numbers through the runner, and `bikeofc compare` on what it stored: trial k of
// two points with the same parameters is stored bit-identical under "random_numbers":
// "common", the comparison of such points is paired (and exactly zero), and points of an
// independent experiment are compared as independent samples, saying so. The database's
// adjacent_comparison view gives what `compare` gives for each adjacent pair, and
// `bikeofc plot --reference` draws the differences, saying whether they are paired.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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

  // The view's row of each adjacent pair (points 0-1 and 1-2 of each experiment) is what
  // compare says of the pair (its t quantile to 2e-7 of the interval's half-width).
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(database.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* rows = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db,
                               "SELECT experiment_id, point_a, point_b, paired, skid_difference, "
                               "skid_difference_low, skid_difference_high, "
                               "rms_cog_lean_difference, rms_cog_lean_difference_low, "
                               "rms_cog_lean_difference_high FROM adjacent_comparison "
                               "ORDER BY experiment_id, point_a",
                               -1, &rows, nullptr),
            SQLITE_OK)
      << sqlite3_errmsg(db);
  int checked = 0;
  while (sqlite3_step(rows) == SQLITE_ROW) {
    const std::string a = std::to_string(sqlite3_column_int64(rows, 0)) + ":" +
                          std::to_string(sqlite3_column_int64(rows, 1));
    const std::string b = std::to_string(sqlite3_column_int64(rows, 0)) + ":" +
                          std::to_string(sqlite3_column_int64(rows, 2));
    SCOPED_TRACE(a + " " + b);
    const nlohmann::json c = compare_json(harness, database, a, b);
    EXPECT_EQ(sqlite3_column_int(rows, 3) == 1, c["paired"].get<bool>());
    EXPECT_NEAR(sqlite3_column_double(rows, 4), c["skid_difference"].get<double>(), 1e-15);
    EXPECT_NEAR(sqlite3_column_double(rows, 5), c["skid_difference_low"].get<double>(), 1e-12);
    EXPECT_NEAR(sqlite3_column_double(rows, 6), c["skid_difference_high"].get<double>(), 1e-12);
    const double difference = c["rms_cog_lean_difference"].get<double>();
    const double half = c["rms_cog_lean_difference_high"].get<double>() - difference;
    EXPECT_NEAR(sqlite3_column_double(rows, 7), difference, 1e-15);
    EXPECT_NEAR(sqlite3_column_double(rows, 8), difference - half, 2e-7 * half + 1e-18);
    EXPECT_NEAR(sqlite3_column_double(rows, 9), difference + half, 2e-7 * half + 1e-18);
    ++checked;
  }
  sqlite3_finalize(rows);
  sqlite3_close(db);
  EXPECT_EQ(checked, 4);

  // The differences to speed_fraction = 1 (points 0 and 1) drawn as SVG, paired or not.
  for (const auto& [id, pairing] :
       {std::pair{"1", "paired by trial"}, std::pair{"2", "independent samples"}}) {
    const std::string image = harness.file(std::string("differences-") + id + ".svg").string();
    const CommandResult plot = harness.run_cli(
        {"plot", id, "--db", database, "--reference", "speed_fraction=1", "--out", image});
    ASSERT_EQ(plot.exit_code, 0) << plot.output;
    std::ifstream in(image);
    std::stringstream svg;
    svg << in.rdbuf();
    EXPECT_NE(svg.str().find("skid probability, point - reference"), std::string::npos);
    // The pairing and the conventions are the caption, beside the figure (FILE.txt).
    std::ifstream caption_file(image + ".txt");
    std::stringstream caption;
    caption << caption_file.rdbuf();
    EXPECT_NE(caption.str().find(pairing), std::string::npos) << id << ": " << caption.str();
    EXPECT_NE(caption.str().find("conventions: damping literal"), std::string::npos);
  }
  // Every results header names the conventions the experiment ran under.
  const CommandResult results = harness.run_cli({"results", "1", "--db", database});
  EXPECT_NE(results.output.find("conventions: damping literal, hip_torque internal, slip_angle "
                                "linear, kalman predictor, noise_model paper, "
                                "delay_compensation naive"),
            std::string::npos)
      << results.output;
  const CommandResult no_axis =
      harness.run_cli({"plot", "1", "--db", database, "--reference", "noise=0.1"});
  EXPECT_EQ(no_axis.exit_code, 2) << no_axis.output;
  EXPECT_NE(no_axis.output.find("not a swept axis of experiment 1 (its axes: speed_fraction)"),
            std::string::npos)
      << no_axis.output;
  const CommandResult no_value =
      harness.run_cli({"plot", "1", "--db", database, "--reference", "speed_fraction=0.5"});
  EXPECT_EQ(no_value.exit_code, 2) << no_value.output;
  EXPECT_NE(no_value.output.find("no point has speed_fraction = 0.5 (its values: 1, 0.9)"),
            std::string::npos)
      << no_value.output;
}

}  // namespace
}  // namespace bikeofc::testing
