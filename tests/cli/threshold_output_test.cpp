// `bikeofc results` and `bikeofc plot` of a threshold experiment (docs/ADAPTIVE.md): the
// thresholds table in every format, and the figure of fitted curves, binned trials and
// thresholds with their intervals.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_process.hpp"
#include "stored_thresholds.hpp"

namespace {

TEST(ThresholdOutput, ResultsListEveryThresholdWithItsIntervalTrialsAndStatus) {
  const StoredThresholds stored;
  const Output table = run_bikeofc(stored.command("results " + std::to_string(stored.id())));
  ASSERT_EQ(table.exit_code, 0) << table.text;
  EXPECT_NE(table.text.find("the speed_fraction at which 50% of trials skid"), std::string::npos)
      << table.text;
  EXPECT_NE(table.text.find("128 trials in 4 thresholds (budget 160)"), std::string::npos)
      << table.text;
  EXPECT_NE(table.text.find("[0.9085, 0.9175]"), std::string::npos) << table.text;
  EXPECT_NE(table.text.find("budget_spent"), std::string::npos);
  EXPECT_NE(table.text.find("converged"), std::string::npos);

  const Output csv =
      run_bikeofc(stored.command("results " + std::to_string(stored.id()) + " --format csv"));
  ASSERT_EQ(csv.exit_code, 0) << csv.text;
  std::istringstream lines(csv.text);
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  // CSV lines end in CRLF (RFC 4180).
  for (std::string* text : {&header, &first})
    if (!text->empty() && text->back() == '\r') text->pop_back();
  EXPECT_EQ(header,
            "grid_point,noise,edge,status,range,estimate,interval_low,interval_high,credibility,"
            "trials,skids,rounds,curve_threshold,curve_slope,curve_lapse");
  EXPECT_EQ(first.substr(0, 37), "0,0.01,lower,converged,inside,0.9125,");

  const Output json =
      run_bikeofc(stored.command("results " + std::to_string(stored.id()) + " --format json"));
  ASSERT_EQ(json.exit_code, 0) << json.text;
  int count = 0;
  for (const auto& object : nlohmann::json::parse(json.text)) {  // one array
    EXPECT_EQ(object.at("stimulus"), "speed_fraction");
    EXPECT_TRUE(object.contains("noise"));
    EXPECT_LT(object.at("interval_low").get<double>(), object.at("estimate").get<double>());
    EXPECT_EQ(object.at("range"), "inside");
    ++count;
  }
  EXPECT_EQ(count, 4);

  // --trials lists the trials as for any experiment.
  const Output trials =
      run_bikeofc(stored.command("results " + std::to_string(stored.id()) + " --trials"));
  ASSERT_EQ(trials.exit_code, 0) << trials.text;
  EXPECT_NE(trials.text.find("speed_fraction"), std::string::npos);
}

TEST(ThresholdOutput, ThePlotDrawsCurvesBinnedTrialsAndThresholdsPerGridPoint) {
  const StoredThresholds stored;
  const std::string out = stored.file("thresholds.svg").string();
  const Output plot = run_bikeofc(
      stored.command("plot " + std::to_string(stored.id()) + " --out " + out + " --keep-script"));
  ASSERT_EQ(plot.exit_code, 0) << plot.text;
  std::ifstream svg_file(out);
  std::stringstream svg;
  svg << svg_file.rdbuf();
  EXPECT_NE(svg.str().find("noise = 0.01"), std::string::npos);
  EXPECT_NE(svg.str().find("noise = 0.02"), std::string::npos);
  EXPECT_NE(svg.str().find("95% credible interval"), std::string::npos);
  EXPECT_NE(svg.str().find("lower 0.9125 [0.9085, 0.9175], 24 trials"), std::string::npos);
  // The data: the first grid point's binned levels (0.9: 4 of 4 skid, 0.92: 2 of 4, 0.96: 0).
  std::ifstream data_file(out + ".dat");
  std::stringstream data;
  data << data_file.rdbuf();
  EXPECT_NE(data.str().find("0.9 1 "), std::string::npos) << data.str();
  EXPECT_NE(data.str().find("0.92 0.5 "), std::string::npos) << data.str();
  EXPECT_NE(data.str().find("0.96 0 "), std::string::npos) << data.str();
  EXPECT_NE(data.str().find("0.9125 0.5 0.9085 0.9175"), std::string::npos) << data.str();
}

}  // namespace
