#pragma once
// A threshold experiment in a result database, for the tests of its views (`results`,
// `plot`, the dashboard) and of its rows in the store: the SDP's speed window (both edges,
// stimulus speed_fraction on [0.9, 1.1] in 11 levels, target 0.5) at two noise levels.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"

/// The speed-window spec, `trial_budget` trials per threshold.
inline bikeofc::spec::ExperimentSpec speed_window_spec(std::int64_t trial_budget) {
  return bikeofc::spec::parse_experiment({{"name", "speed-window"},
                                          {"kind", "threshold"},
                                          {"model", "sdp"},
                                          {"sweep", {{"noise", {0.01, 0.02}}}},
                                          {"threshold",
                                           {{"stimulus", "speed_fraction"},
                                            {"range", {0.9, 1.1}},
                                            {"levels", 11},
                                            {"target", 0.5},
                                            {"window", {{"inside", 1.0}}},
                                            {"trial_budget", trial_budget}}}});
}

// The speed window stored: four thresholds (lower converged, upper budget_spent), and 4
// trials at each of three levels of the first grid point (0.9: 4 skid, 0.92: 2, 0.96: 0).
// Removed with its directory.
class StoredThresholds {
 public:
  StoredThresholds() {
    directory_ = std::filesystem::temp_directory_path() /
                 ("bikeofc-cli-threshold-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(directory_);
    database_ = (directory_ / "results.db").string();
    bikeofc::storage::ResultStore store(database_);
    id_ = store.create_experiment(speed_window_spec(40), "0.1.0");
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
  const std::string& database() const { return database_; }
  std::filesystem::path file(const std::string& name) const { return directory_ / name; }
  std::int64_t id() const { return id_; }

 private:
  std::filesystem::path directory_;
  std::string database_;
  std::int64_t id_ = 0;
};
