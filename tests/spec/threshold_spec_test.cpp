// Specs of adaptive threshold experiments ("kind": "threshold", docs/ADAPTIVE.md): the
// stimulus becomes the last axis, the threshold object's fields are read and refused naming
// the field and its allowed values, and the store's reading of the kind gives the same
// computation back.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/spec/threshold_edges.hpp"
#include "spec_errors.hpp"

namespace bikeofc::spec {
namespace {

using nlohmann::json;
using spec_test::errors_of;

json noise_threshold() {
  return json{{"name", "noise threshold"},
              {"kind", "threshold"},
              {"model", "sdp"},
              {"sweep", {{"speed_fraction", {0.95, 1.0, 1.05}}}},
              {"threshold",
               {{"stimulus", "noise"},
                {"range", {0.002, 0.1}},
                {"scale", "log"},
                {"levels", 21},
                {"target", 0.05},
                {"trial_budget", 300},
                {"round_size", 12},
                {"prior", {{"slope", {1, 100}}, {"lapse_points", 2}}}}}};
}

TEST(ThresholdSpec, StimulusIsTheLastAxisOnItsScale) {
  const ExperimentSpec spec = parse_experiment(noise_threshold());
  ASSERT_EQ(spec.point_count(), 3 * 21);
  EXPECT_EQ(spec.axes, (std::vector<std::string>{"speed_fraction", "noise"}));
  const auto* threshold = std::get_if<ThresholdComputation>(&spec.computation);
  ASSERT_NE(threshold, nullptr);
  EXPECT_EQ(threshold->stimulus, "noise");
  EXPECT_EQ(threshold->axis.scale, analysis::AxisScale::log);
  EXPECT_EQ(threshold->prior.slope_max, 100.0);
  EXPECT_EQ(threshold->prior.lapse_points, 2);
  EXPECT_EQ(threshold->thresholds_per_grid_point(), 1);
  // Levels fastest, exactly logspace(low, high, levels).
  const auto levels = logspace(0.002, 0.1, 21);
  for (std::int64_t i = 0; i < 21; ++i) {
    EXPECT_EQ(spec.point(21 + i).values.at("noise").get<double>(), levels[i]);
    EXPECT_EQ(spec.point(21 + i).point.controller.noise.steer, levels[i]);
    EXPECT_EQ(spec.point(21 + i).values.at("speed_fraction").get<double>(), 1.0);
  }
  EXPECT_EQ(spec.results_total(), 3 * 300);
  EXPECT_STREQ(kind_name(spec.computation), "threshold");
}

TEST(ThresholdSpec, WindowHasTwoEdgesPerGridPoint) {
  json document = noise_threshold();
  document["threshold"].erase("scale");
  document["threshold"]["range"] = {0.01, 0.05};
  document["threshold"]["window"] = {{"inside", 0.03}};
  const ExperimentSpec spec = parse_experiment(document);
  const auto& threshold = std::get<ThresholdComputation>(spec.computation);
  EXPECT_EQ(threshold.window_inside, 0.03);
  EXPECT_EQ(threshold.thresholds_per_grid_point(), 2);
  EXPECT_EQ(spec.results_total(), 3 * 2 * 300);
}

TEST(ThresholdSpec, StoreReadsTheSameComputationBack) {
  const ExperimentSpec spec = parse_experiment(noise_threshold());
  const auto read = computation_of_kind("threshold", std::nullopt, spec.document.dump());
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(*read, spec.computation);
  EXPECT_FALSE(computation_of_kind("threshold", 10, spec.document.dump()).has_value());
  EXPECT_FALSE(computation_of_kind("threshold", std::nullopt, "{}").has_value());
}

struct RefusedCase {
  const char* what;
  json patch;  // merged into the threshold object (a null removes the key)
  const char* pointer;
  const char* message;
};

class ThresholdSpecRefuses : public ::testing::TestWithParam<RefusedCase> {};

TEST_P(ThresholdSpecRefuses, NamingTheFieldAndWhatIsAllowed) {
  json document = noise_threshold();
  document["threshold"].merge_patch(GetParam().patch);
  const auto errors = errors_of(document);
  ASSERT_EQ(errors.size(), 1u) << (errors.empty() ? "" : errors[0].message);
  EXPECT_EQ(errors[0].pointer, GetParam().pointer);
  EXPECT_NE(errors[0].message.find(GetParam().message), std::string::npos) << errors[0].message;
}

INSTANTIATE_TEST_SUITE_P(
    Fields, ThresholdSpecRefuses,
    ::testing::Values(
        RefusedCase{
            "target", {{"target", 1.5}}, "/threshold/target", "target = 1.5: must be in (0, 1)"},
        RefusedCase{"levels",
                    {{"levels", 3}},
                    "/threshold/levels",
                    "levels = 3: must be an integer in [5, 1001]"},
        RefusedCase{"stimulus",
                    {{"stimulus", "model"}},
                    "/threshold/stimulus",
                    "stimulus = \"model\": must be one of"},
        RefusedCase{"range end",
                    {{"range", {0.002, 20}}},
                    "/threshold/range/1",
                    "noise = 20: must be a number in"},
        RefusedCase{"log of zero",
                    {{"stimulus", "motor_delay"}, {"range", {0, 0.1}}},
                    "/threshold/range",
                    "a log axis needs low > 0"},
        RefusedCase{"typo", {{"targte", 0.5}}, "/threshold/targte", "did you mean \"target\"?"},
        RefusedCase{"no stop",
                    {{"trial_budget", nullptr}},
                    "/threshold",
                    "\"interval_width\", \"trial_budget\" or both"},
        RefusedCase{"round",
                    {{"round_size", 0}},
                    "/threshold/round_size",
                    "round_size = 0: must be an integer in [1, 10000]"},
        RefusedCase{"prior",
                    {{"prior", {{"lapse_max", 0.5}}}},
                    "/threshold/prior/lapse_max",
                    "lapse_max = 0.5: must be in [0, 0.2]"},
        RefusedCase{"window edge",
                    {{"window", {{"inside", 0.0021}}}},
                    "/threshold/window/inside",
                    "at least 3 of the 21 levels"},
        RefusedCase{"window and direction",
                    {{"window", {{"inside", 0.01}}}, {"direction", "rising"}},
                    "/threshold/direction",
                    "not both"},
        RefusedCase{"width",
                    {{"interval_width", -1}},
                    "/threshold/interval_width",
                    "interval_width = -1: must be in (0, 0.098)"}),
    [](const ::testing::TestParamInfo<RefusedCase>& info) {
      std::string name = info.param.what;
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

TEST(ThresholdSpec, RefusesTrialsAStimulusSweptTwiceAndAThresholdOfAnotherKind) {
  json document = noise_threshold();
  document["trials"] = 10;
  auto errors = errors_of(document);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/trials");
  EXPECT_NE(errors[0].message.find("places its own trials"), std::string::npos);

  document = noise_threshold();
  document["sweep"]["noise"] = {0.01, 0.02};
  errors = errors_of(document);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/threshold/stimulus");
  EXPECT_NE(errors[0].message.find("also a sweep axis"), std::string::npos);

  document = noise_threshold();
  document["combine"] = "zip";
  errors = errors_of(document);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/combine");

  document = noise_threshold();
  document.erase("kind");
  document["trials"] = 10;
  errors = errors_of(document);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/threshold");
  EXPECT_NE(errors[0].message.find("add \"kind\": \"threshold\""), std::string::npos);

  document = noise_threshold();
  document.erase("threshold");
  errors = errors_of(document);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/threshold");
}

TEST(ThresholdSpec, BudgetCountsAgainstTheResultLimit) {
  json document = noise_threshold();
  SpecLimits limits;
  limits.max_results_per_experiment = 899;  // 3 thresholds x 300 trials = 900
  const auto errors = errors_of(document, limits);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/threshold/trial_budget");
  EXPECT_NE(errors[0].message.find("max_results_per_experiment"), std::string::npos);
}

TEST(ThresholdSpec, AnIntervalPinnedAtAnEndOfTheRangeIsFlaggedAsPossiblyBeyondIt) {
  // The log range [0.002, 0.1] with the default 201 prior cells: a cell is ln(50) / 201 wide
  // in ln x. Values of the SDP's noise threshold at speed fractions 1.05 and 0.95
  // (docs/ADAPTIVE.md): every level skids, or none does.
  const auto spec = parse_experiment(noise_threshold());
  const auto& threshold = std::get<ThresholdComputation>(spec.computation);
  EXPECT_STREQ(threshold_range_side(threshold, "single", 0.00200, 0.00204), "below");
  EXPECT_STREQ(threshold_range_side(threshold, "single", 0.0981, 0.0999), "above");
  EXPECT_STREQ(threshold_range_side(threshold, "single", 0.02071, 0.02630), "inside");
  EXPECT_STREQ(threshold_range_side(threshold, "single", 0.002, 0.1), "inside")
      << "reaching both ends says nothing about a side";
  // One cell from the end is the line: just inside it, just outside.
  const double cell = std::log(50.0) / 201.0;
  EXPECT_STREQ(threshold_range_side(threshold, "single", 0.002 * std::exp(0.99 * cell), 0.05),
               "below");
  EXPECT_STREQ(threshold_range_side(threshold, "single", 0.002 * std::exp(1.01 * cell), 0.05),
               "inside");
  // A window's edges each on their own side: the lower edge's range ends at `inside`.
  json window = noise_threshold();
  window["threshold"].erase("scale");
  window["threshold"]["range"] = {0.9, 1.1};
  window["threshold"]["window"] = {{"inside", 1.0}};
  const ExperimentSpec window_spec = parse_experiment(window);
  const auto& edges = std::get<ThresholdComputation>(window_spec.computation);
  EXPECT_STREQ(threshold_range_side(edges, "lower", 0.95, 0.9999), "above");
  EXPECT_STREQ(threshold_range_side(edges, "upper", 1.0001, 1.05), "below");
  EXPECT_THROW(threshold_range_side(edges, "single", 0.95, 0.99), std::invalid_argument);
}

}  // namespace
}  // namespace bikeofc::spec
