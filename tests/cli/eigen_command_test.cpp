// `bikeofc eigen` as a user runs it: the benchmark bicycle's weave and capsize speeds equal
// Meijaard et al. (2007)'s, and bad options are refused naming the option.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_process.hpp"

namespace {

TEST(EigenCommand, TheBenchmarkBicycleAloneHasMeijaardsWeaveAndCapsizeSpeeds) {
  std::ifstream in(std::string(BIKEOFC_TEST_DATA_DIR) + "/meijaard2007.json");
  const nlohmann::json speeds = nlohmann::json::parse(in)["speeds_m_per_s"];
  const Output run =
      run_bikeofc("eigen --model bdp --bicycle meijaard2007 --no-upper-body --format json");
  ASSERT_EQ(run.exit_code, 0) << run.text;
  const nlohmann::json out = nlohmann::json::parse(run.text);
  ASSERT_EQ(out["changes"].size(), 2u) << run.text;
  EXPECT_EQ(out["changes"][0]["name"], "weave");
  EXPECT_NEAR(out["changes"][0]["speed"].get<double>(), speeds["weave"].get<double>(), 1e-6);
  EXPECT_EQ(out["changes"][1]["name"], "capsize");
  EXPECT_NEAR(out["changes"][1]["speed"].get<double>(), speeds["capsize"].get<double>(), 1e-6);
  EXPECT_EQ(out["speeds"].size(), 101u);
  EXPECT_EQ(out["speeds"][0]["eigenvalues"].size(), 4u);
}

TEST(EigenCommand, TheTablePrintsTheSpeedsOfStabilityChange) {
  const Output run = run_bikeofc("eigen --model bdp --bicycle meijaard2007 --no-upper-body");
  ASSERT_EQ(run.exit_code, 0) << run.text;
  EXPECT_NE(run.text.find("# weave speed 4.29238"), std::string::npos) << run.text;
  EXPECT_NE(run.text.find("# capsize speed 6.02426"), std::string::npos) << run.text;
}

TEST(EigenCommand, BadOptionsAreRefusedNamingTheOptionWithExitCode2) {
  const Output model = run_bikeofc("eigen --model tricycle");
  EXPECT_EQ(model.exit_code, 2);
  EXPECT_NE(model.text.find("--model"), std::string::npos) << model.text;
  EXPECT_NE(model.text.find("{sdp,bdp}"), std::string::npos) << model.text;
  const Output speeds = run_bikeofc("eigen --speeds 3,2");
  EXPECT_EQ(speeds.exit_code, 2);
  EXPECT_NE(speeds.text.find("--speeds 3,2: speeds must ascend"), std::string::npos) << speeds.text;
  const Output upper = run_bikeofc("eigen --model sdp --no-upper-body");
  EXPECT_EQ(upper.exit_code, 2);
  EXPECT_NE(upper.text.find("--no-upper-body"), std::string::npos) << upper.text;
}

}  // namespace
