// `bikeofc results` and `bikeofc plot` of a threshold experiment (docs/ADAPTIVE.md): the
// thresholds table in every format, and the figure of fitted curves, binned trials and
// thresholds with their intervals.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "bikeofc/storage/result_store.hpp"
#include "cli_process.hpp"

namespace {

// A speed window at two noise levels: four thresholds, a few trials at three levels of the
// first grid point.
class StoredThresholds {
 public:
  StoredThresholds() {
    directory_ = std::filesystem::temp_directory_path() /
                 ("bikeofc-cli-threshold-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(directory_);
    database_ = (directory_ / "results.db").string();
    bikeofc::storage::ResultStore store(database_);
    const auto spec = bikeofc::spec::parse_experiment({{"name", "speed-window"},
                                                       {"kind", "threshold"},
                                                       {"model", "sdp"},
                                                       {"sweep", {{"noise", {0.01, 0.02}}}},
                                                       {"threshold",
                                                        {{"stimulus", "speed_fraction"},
                                                         {"range", {0.9, 1.1}},
                                                         {"levels", 11},
                                                         {"target", 0.5},
                                                         {"window", {{"inside", 1.0}}},
                                                         {"trial_budget", 40}}}});
    id_ = store.create_experiment(spec, "0.1.0");
    std::vector<bikeofc::storage::StoredTrial> trials;
    for (const auto& [point, skids] : std::vector<std::pair<int, int>>{{0, 4}, {1, 2}, {3, 0}}) {
      for (int trial = 0; trial < 4; ++trial) {
        bikeofc::storage::StoredTrial t;
        t.experiment_id = id_;
        t.point = point;
        t.trial = trial;
        t.result.skid = trial < skids;
        if (t.result.skid) t.result.skid_time = 3.0;
        t.worker = "w";
        t.core_version = "0.1.0";
        trials.push_back(t);
      }
    }
    store.insert_trials(trials);
    std::vector<bikeofc::storage::StoredThreshold> rows;
    for (int grid_point = 0; grid_point < 2; ++grid_point) {
      for (const char* edge : {"lower", "upper"}) {
        bikeofc::storage::StoredThreshold row;
        row.experiment_id = id_;
        row.grid_point = grid_point;
        row.edge = edge;
        row.values = {{"noise", grid_point == 0 ? 0.01 : 0.02}};
        const bool lower = row.edge == "lower";
        row.status = lower ? "converged" : "budget_spent";
        row.estimate = lower ? 0.9125 : 1.0375;
        row.interval_low = row.estimate - 0.004;
        row.interval_high = row.estimate + 0.005;
        row.credibility = 0.95;
        row.trials = lower ? 24 : 40;
        row.skids = 11;
        row.rounds = lower ? 3 : 5;
        row.curve_threshold = row.estimate;
        row.curve_slope = 40.0;
        row.curve_lapse = 0.01;
        rows.push_back(row);
      }
    }
    store.store_thresholds(rows);
    store.set_status(id_, bikeofc::storage::ExperimentStatus::done);
  }
  ~StoredThresholds() {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
  }
  std::string command(const std::string& arguments) const {
    return arguments + " --db " + database_;
  }
  std::filesystem::path file(const std::string& name) const { return directory_ / name; }
  std::int64_t id() const { return id_; }

 private:
  std::filesystem::path directory_;
  std::string database_;
  std::int64_t id_ = 0;
};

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
  std::istringstream objects(json.text);
  std::string line;
  int count = 0;
  while (std::getline(objects, line)) {
    const auto object = nlohmann::json::parse(line);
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
