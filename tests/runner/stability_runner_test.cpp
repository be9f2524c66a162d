// Stability experiments ("kind": "stability", MODEL.md section 5) through the real runner:
// `bikeofc run` with its coordinator and worker processes computes each point's linear
// stability exactly as the in-process core does, stores it in SQLite, and `bikeofc results`
// and `bikeofc plot` show it.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

// Two experiments: a (kb1, kb2) map of [W]'s rider, and naive OFC against the motor delay.
std::string stability_specs() {
  const nlohmann::json rider{
      {"name", "rider-map"},
      {"kind", "stability"},
      {"model", "sdp"},
      {"dt", 0.005},
      {"parameters", {{"controller", "pd_delay"}, {"subject", "B"}, {"speed", 2.0}}},
      {"sweep", nlohmann::json::array(
                    {{{"kb1", {{"linspace", {5, 20, 4}}}}}, {{"kb2", {{"linspace", {1, 9, 5}}}}}})},
      {"combine", "grid"}};
  const nlohmann::json ofc{{"name", "ofc-delay"},
                           {"kind", "stability"},
                           {"model", "sdp"},
                           {"sweep", {{"motor_delay", {0.0, 0.04, 0.08, 0.1, 0.12}}}}};
  return nlohmann::json{{"experiments", {rider, ofc}}}.dump(2);
}

TEST(StabilityRunner, WorkersComputeWhatTheCoreComputesAndResultsAndPlotShowIt) {
  RunnerHarness harness;
  const std::string spec_path = harness.write_file("maps.json", stability_specs());
  const std::string database = harness.file("maps.db").string();
  const CommandResult run =
      harness.run_cli({"run", spec_path, "--db", database, "--workers", "2", "--domain",
                       std::to_string(harness.domain()), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const std::vector<spec::ExperimentSpec> specs = spec::parse_spec_text(stability_specs());
  storage::ResultStore store(database, storage::OpenMode::read_only);
  int unstable_rider = 0, stable_rider = 0;
  for (std::int64_t id : {1, 2}) {
    const auto experiment = store.experiment(id);
    ASSERT_TRUE(experiment);
    EXPECT_EQ(experiment->status, storage::ExperimentStatus::done);
    EXPECT_EQ(experiment->computation, spec::Computation{spec::StabilityComputation{}});
    const auto rows = store.point_stabilities(id);
    const spec::ExperimentSpec& spec = specs[static_cast<std::size_t>(id - 1)];
    ASSERT_EQ(static_cast<std::int64_t>(rows.size()), spec.point_count());
    EXPECT_EQ(experiment->results_done, static_cast<std::int64_t>(rows.size()));
    EXPECT_EQ(experiment->results_total, spec.point_count());  // analyses, not trials
    for (std::size_t i = 0; i < rows.size(); ++i) {
      ASSERT_TRUE(rows[i].stability) << "experiment " << id << " point " << i;
      const core::PointStability& stored = *rows[i].stability;
      const core::PointStability expected =
          core::point_stability(spec.point(static_cast<std::int64_t>(i)).point);
      // Bit for bit: the same build computes the same doubles on any worker.
      EXPECT_EQ(stored.sampled.spectral_radius, expected.sampled.spectral_radius) << id << "/" << i;
      EXPECT_EQ(stored.sampled.stable, expected.sampled.stable);
      EXPECT_EQ(stored.sampled.dimension, expected.sampled.dimension);
      ASSERT_EQ(stored.continuous.has_value(), id == 1);
      ASSERT_EQ(expected.continuous.has_value(), id == 1);
      if (id == 1) {
        EXPECT_EQ(stored.continuous->spectral_abscissa, expected.continuous->spectral_abscissa);
        EXPECT_EQ(stored.continuous->rightmost_frequency, expected.continuous->rightmost_frequency);
        EXPECT_EQ(stored.continuous->stable, expected.continuous->stable);
        EXPECT_EQ(stored.continuous->residual, expected.continuous->residual);
        (stored.continuous->stable ? stable_rider : unstable_rider) += 1;
      }
    }
    if (id == 2) {
      // Naive OFC on the SDP: stable up to 0.08 s of motor delay, unstable from 0.10 s.
      EXPECT_TRUE(rows[2].stability->sampled.stable);
      EXPECT_FALSE(rows[3].stability->sampled.stable);
    }
  }
  // The map crosses the boundary: both kinds of points are in it.
  EXPECT_GT(stable_rider, 0);
  EXPECT_GT(unstable_rider, 0);

  const CommandResult csv = harness.run_cli({"results", "1", "--db", database, "--format", "csv"});
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  EXPECT_NE(csv.output.find("point,kb1,kb2,spectral_radius,stable,"), std::string::npos)
      << csv.output;
  // Progress counts analyses, and says so.
  const CommandResult status =
      harness.run_cli({"status", "1", "--db", database, "--format", "json"});
  ASSERT_EQ(status.exit_code, 0) << status.output;
  const nlohmann::json progress = nlohmann::json::parse(status.output).at(0);
  EXPECT_EQ(progress.at("kind"), "stability");
  EXPECT_EQ(progress.at("results"), "analyses");
  EXPECT_EQ(progress.at("results_done"), specs[0].point_count());
  EXPECT_EQ(progress.at("results_total"), specs[0].point_count());
  EXPECT_FALSE(progress.contains("trials_done"));
  const CommandResult listed = harness.run_cli({"experiments", "--db", database});
  ASSERT_EQ(listed.exit_code, 0) << listed.output;
  EXPECT_NE(listed.output.find("analyses"), std::string::npos) << listed.output;
  EXPECT_EQ(listed.output.find("trials"), std::string::npos) << listed.output;
  const CommandResult trials = harness.run_cli({"results", "1", "--db", database, "--trials"});
  EXPECT_EQ(trials.exit_code, 2) << trials.output;
  const std::string image = harness.file("map.png").string();
  const CommandResult plot = harness.run_cli({"plot", "1", "--db", database, "--out", image});
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  EXPECT_GT(std::filesystem::file_size(image), 5000u);
  const CommandResult line =
      harness.run_cli({"plot", "2", "--db", database, "--out", harness.file("ofc.svg").string()});
  ASSERT_EQ(line.exit_code, 0) << line.output;
}

}  // namespace
}  // namespace bikeofc::testing
