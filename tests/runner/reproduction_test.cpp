// The whole-paper spec (schemas/examples/maris2023/all.json) at 20 trials per point through
// `bikeofc run`: the qualitative claims of Maris (2023) that already hold at that size.
// docs/REPRODUCTION.md has the full-size numbers.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

using Summaries = std::vector<storage::PointSummary>;

double value(const storage::PointSummary& point, const std::string& axis) {
  return point.values.at(axis).get<double>();
}

using Paper = std::map<std::string, Summaries>;

const Summaries& experiment(const Paper& paper, const std::string& name) {
  const auto found = paper.find(name);
  if (found == paper.end()) throw std::runtime_error("no experiment " + name);
  return found->second;
}

void every_study_of_both_models_completes(const Paper& paper) {
  EXPECT_EQ(paper.size(), 10u);
  for (const auto& [name, points] : paper) {
    for (const auto& point : points) EXPECT_EQ(point.trials, 20) << name;
  }
}

void skid_rate_rises_with_noise_on_both_models(const Paper& paper) {
  for (const char* name : {"maris2023-fig6-sdp-noise", "maris2023-fig6-bdp-noise"}) {
    const Summaries& points = experiment(paper, name);
    EXPECT_EQ(points.front().skids, 0) << name << ": no skid at the lowest noise";
    EXPECT_GE(points.back().skid_pct, 30.0) << name << ": skids at the highest noise";
    // Rising: the upper half of the noise range skids more than the lower half.
    double lower = 0, upper = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      (i < points.size() / 2 ? lower : upper) += points[i].skids;
    EXPECT_GT(upper, lower) << name;
  }
}

void sdp_is_balanced_only_near_the_true_speed(const Paper& paper) {
  for (const auto& point : experiment(paper, "maris2023-fig9-sdp-speed-literal")) {
    const double fraction = value(point, "speed_fraction");
    if (std::abs(fraction - 1.0) < 1e-9) {
      EXPECT_EQ(point.skids, 0) << "success at the true speed";
    }
    if (fraction < 0.905 || fraction > 1.02) {
      EXPECT_GE(point.skid_pct, 90.0) << "failure at " << fraction;
    }
  }
}

void bdp_tolerates_a_wider_speed_window_than_the_sdp(const Paper& paper) {
  for (const auto& point : experiment(paper, "maris2023-fig9-bdp-speed-literal")) {
    const double fraction = value(point, "speed_fraction");
    if (fraction > 0.9 && fraction < 1.05) {
      EXPECT_EQ(point.skids, 0) << fraction;
    }
    if (fraction < 0.61) {
      EXPECT_GE(point.skid_pct, 90.0) << fraction;
    }
  }
}

void critical_damping_makes_the_sdp_hardly_ever_skid(const Paper& paper) {
  // MODEL.md section 6 item 1: the damping convention decides [M]'s study 3 conclusion.
  for (const auto& point : experiment(paper, "maris2023-fig9-sdp-speed-critical"))
    EXPECT_EQ(point.skids, 0);
}

void lean_angles_stay_far_below_the_comfort_bound(const Paper& paper) {
  for (const auto& [name, points] : paper) {
    for (const auto& point : points) {
      if (point.skids < point.trials) {
        EXPECT_LT(point.rms_cog_lean_mean, 0.2637 / 2) << name;
      }
    }
  }
}

TEST(PaperAtReducedSize, ReproducesThePublishedQualitativeClaims) {
  RunnerHarness harness;
  std::ifstream in(std::string(BIKEOFC_TEST_SCHEMAS) + "/examples/maris2023/all.json");
  nlohmann::json spec = nlohmann::json::parse(in);
  for (auto& study : spec["experiments"]) study["trials"] = 20;
  const std::string spec_file = harness.write_file("paper-20.json", spec.dump(2));
  const std::string database = harness.file("paper.db").string();
  const CommandResult run = harness.run_cli({"run", spec_file, "--db", database, "--workers", "2",
                                             "--domain", std::to_string(harness.domain())},
                                            {}, std::chrono::seconds(600));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  Paper paper;
  storage::ResultStore store(database, storage::OpenMode::read_only);
  for (const auto& study : store.experiments()) {
    EXPECT_EQ(study.status, storage::ExperimentStatus::done) << study.name;
    paper[study.name] = store.point_summaries(study.id);
  }
  // One run, several claims: each is reported on its own when it fails.
  {
    SCOPED_TRACE("every study of both models completes");
    every_study_of_both_models_completes(paper);
  }
  {
    SCOPED_TRACE("skid rate rises with noise on both models");
    skid_rate_rises_with_noise_on_both_models(paper);
  }
  {
    SCOPED_TRACE("SDP balanced only near the true speed");
    sdp_is_balanced_only_near_the_true_speed(paper);
  }
  {
    SCOPED_TRACE("BDP tolerates a wider speed window");
    bdp_tolerates_a_wider_speed_window_than_the_sdp(paper);
  }
  {
    SCOPED_TRACE("critical damping makes the SDP hardly ever skid");
    critical_damping_makes_the_sdp_hardly_ever_skid(paper);
  }
  {
    SCOPED_TRACE("lean angles stay far below the comfort bound");
    lean_angles_stay_far_below_the_comfort_bound(paper);
  }
}

TEST(ShippedExample, ResultsPrintThePerPointTableWithWilsonIntervals) {
  RunnerHarness harness;
  const std::string database = harness.file("quick.db").string();
  const CommandResult run =
      harness.run_cli({"run", std::string(BIKEOFC_TEST_SCHEMAS) + "/examples/quick.json", "--db",
                       database, "--workers", "2", "--domain", std::to_string(harness.domain())});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const CommandResult table = harness.run_cli({"results", "1", "--db", database});
  ASSERT_EQ(table.exit_code, 0) << table.output;
  EXPECT_NE(table.output.find("95% CI"), std::string::npos) << table.output;
  EXPECT_NE(table.output.find("speed_fraction"), std::string::npos) << table.output;
  const CommandResult json =
      harness.run_cli({"results", "1", "--db", database, "--format", "json"});
  ASSERT_EQ(json.exit_code, 0) << json.output;
  // One document: an array of the points (`--format jsonl` gives one object per line).
  const nlohmann::json document = nlohmann::json::parse(json.output);
  ASSERT_TRUE(document.is_array()) << json.output;
  int points = 0;
  for (const nlohmann::json& point : document) {
    ++points;
    const int trials = point.at("trials").get<int>();
    const int skids = point.at("skids").get<int>();
    // Wilson 95% interval of skids out of trials, computed here independently.
    const double z = 1.959963984540054, n = trials, p = skids / n;
    const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
    const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
    EXPECT_NEAR(point.at("skid_ci_low").get<double>(), 100 * (centre - half), 1e-9);
    EXPECT_NEAR(point.at("skid_ci_high").get<double>(), 100 * (centre + half), 1e-9);
    EXPECT_TRUE(point.contains("speed_fraction"));
  }
  EXPECT_EQ(points, 3);
}

}  // namespace
}  // namespace bikeofc::testing
