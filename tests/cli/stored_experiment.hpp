#pragma once
// A result database made for the command-line tests: experiment 1, trials with a long name,
// a two-axis sweep (speed_fraction, then `noise_values` noise levels), some stored trials and
// one failed job; experiment 2, a stability map of the PD rider over (kb1, kb2) with its
// analyses. Removed with its directory.

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"

class StoredExperiment {
 public:
  static constexpr const char* kName = "maris2023-fig9-sdp-speed-noise-and-damping-literal";
  static constexpr const char* kFailure = "worker crashed: out of memory";

  explicit StoredExperiment(int noise_values = 2) {
    directory_ = std::filesystem::temp_directory_path() /
                 ("bikeofc-cli-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(directory_);
    database_ = (directory_ / "results.db").string();
    bikeofc::storage::ResultStore store(database_);
    const auto spec = bikeofc::spec::parse_experiment(nlohmann::json{
        {"name", kName},
        {"model", "sdp"},
        {"trials", 2},
        {"combine", "grid"},
        {"sweep", nlohmann::json::array(
                      {nlohmann::json{{"speed_fraction", {0.9, 1.1}}},
                       nlohmann::json{{"noise", {{"linspace", {0.01, 0.02, noise_values}}}}}})}});
    id_ = store.create_experiment(spec, "0.1.0");
    std::vector<bikeofc::storage::StoredTrial> trials;
    for (std::int64_t point = 0; point < 3; ++point) {
      for (std::int64_t trial = 0; trial < 2; ++trial) {
        bikeofc::storage::StoredTrial t;
        t.experiment_id = id_;
        t.point = point;
        t.trial = trial;
        t.seed = static_cast<std::uint64_t>(10 * point + trial + 1);
        t.result.skid = point == 2;
        t.result.rms_cog_lean = 0.02;
        t.result.max_curvature = 0.1;
        t.result.intervals = 1000;
        t.worker = "worker-a";
        t.core_version = "0.1.0";
        trials.push_back(t);
      }
    }
    store.insert_trials(trials);
    store.record_failed_job(id_, 3, 0, 2, kFailure);
    store.set_status(id_, bikeofc::storage::ExperimentStatus::failed, "2 trials failed");

    const auto map = bikeofc::spec::parse_experiment(nlohmann::json{
        {"name", "kb-plane"},
        {"kind", "stability"},
        {"model", "sdp"},
        {"dt", 0.005},
        {"parameters", {{"controller", "pd_delay"}, {"subject", "A"}, {"speed", 2.0}}},
        {"combine", "grid"},
        {"sweep", nlohmann::json::array({nlohmann::json{{"kb1", {{"linspace", {0, 30, 4}}}}},
                                         nlohmann::json{{"kb2", {{"linspace", {0, 10, 3}}}}}})}});
    stability_id_ = store.create_experiment(map, "0.1.0");
    std::vector<bikeofc::storage::StoredStability> rows;
    for (std::int64_t point = 0; point < map.point_count(); ++point) {
      bikeofc::storage::StoredStability row;
      row.experiment_id = stability_id_;
      row.point = point;
      // A rate from -0.4 to 2.8 1/s: the colour range must say that it saturates.
      const double abscissa = -0.4 + 0.3 * static_cast<double>(point);
      row.stability.sampled = {std::exp(abscissa * 0.005), abscissa < 0, 0, 0, 0.005, 20};
      row.stability.continuous =
          bikeofc::core::ContinuousStability{abscissa, 1.0, abscissa < 0, 1e-12};
      row.worker = "worker-a";
      row.core_version = "0.1.0";
      rows.push_back(row);
    }
    store.insert_stability(rows);
  }
  ~StoredExperiment() {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
  }
  StoredExperiment(const StoredExperiment&) = delete;
  StoredExperiment& operator=(const StoredExperiment&) = delete;

  const std::string& database() const { return database_; }
  std::int64_t id() const { return id_; }
  std::int64_t stability_id() const { return stability_id_; }
  std::filesystem::path file(const std::string& name) const { return directory_ / name; }

 private:
  std::filesystem::path directory_;
  std::string database_;
  std::int64_t id_ = 0;
  std::int64_t stability_id_ = 0;
};
