// The experiment-spec parser: every kind of error is reported at the JSON pointer of the
// bad field, all errors at once; sweeps expand in the documented order and values.

#include "bikeofc/spec/experiment_spec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "spec_errors.hpp"

namespace bikeofc::spec {
namespace {

using spec_test::describe;

using nlohmann::json;

json speed_window() {
  return json::parse(R"({"name": "speed-window", "model": "sdp", "trials": 100, "duration": 60,
    "dt": 0.01, "seed": 1, "parameters": {"noise": 0.015, "damping": "literal"},
    "sweep": {"speed_fraction": {"linspace": [0.9, 1.1, 13]}}, "combine": "grid"})");
}

json minimal() { return json{{"name", "m"}, {"model", "sdp"}, {"trials", 10}}; }

using spec_test::errors_of;

const SpecError* find_error(const std::vector<SpecError>& errors, const std::string& pointer) {
  auto it = std::find_if(errors.begin(), errors.end(),
                         [&](const SpecError& e) { return e.pointer == pointer; });
  return it == errors.end() ? nullptr : &*it;
}

TEST(ExperimentSpec, IssueExampleExpandsIntoThirteenSpeedFractions) {
  const ExperimentSpec spec = parse_experiment(speed_window());
  EXPECT_EQ(spec.name, "speed-window");
  EXPECT_EQ(spec.computation, Computation{TrialsComputation{100}});
  EXPECT_EQ(spec.seed, 1u);
  ASSERT_EQ(spec.axes, std::vector<std::string>{"speed_fraction"});
  ASSERT_EQ(spec.point_count(), 13);
  EXPECT_EQ(spec.results_total(), 1300);
  EXPECT_EQ(spec.point(0).point.controller.speed_fraction, 0.9);  // exact
  EXPECT_EQ(spec.point(spec.point_count() - 1).point.controller.speed_fraction, 1.1);
  EXPECT_EQ(spec.point(6).values,
            json({{"speed_fraction", spec.point(6).point.controller.speed_fraction}}));
  EXPECT_NEAR(spec.point(6).point.controller.speed_fraction, 1.0, 1e-15);  // absolute
  for (std::int64_t index = 0; index < spec.point_count(); ++index) {
    const SweepPoint point = spec.point(index);
    EXPECT_EQ(point.index, index);
    EXPECT_EQ(point.point.controller.noise.steer, 0.015);
    EXPECT_EQ(point.point.controller.noise.hip, 0.015);
    EXPECT_EQ(point.point.controller.noise.sensor, 0.015);
    EXPECT_EQ(point.point.model.joints.damping, core::DampingConvention::literal);
    EXPECT_EQ(point.point.trial.duration, 60.0);
    EXPECT_EQ(point.point.trial.dt, 0.01);
  }
  EXPECT_EQ(spec.hash.size(), 16u);
  EXPECT_EQ(spec.document, speed_window());
}

// "store": "trials" (the default) or "summary" (issue 31); summary blocks for trials
// experiments only, any other value refused naming the field and what is allowed; a spec
// without "store" keeps its hash.
TEST(ExperimentSpec, StoreIsTrialsOrSummaryAndSummaryOnlyForTrialsExperiments) {
  EXPECT_FALSE(stores_summaries(parse_experiment(minimal()).computation));
  json summary = minimal();
  summary["store"] = "summary";
  const ExperimentSpec parsed = parse_experiment(summary);
  EXPECT_TRUE(stores_summaries(parsed.computation));
  EXPECT_EQ(std::get<TrialsComputation>(parsed.computation).trials_per_point, 10);
  EXPECT_NE(parsed.hash, parse_experiment(minimal()).hash);
  json rows = minimal();
  rows["store"] = "trials";
  EXPECT_FALSE(stores_summaries(parse_experiment(rows).computation));
  // The computation read back from a stored spec says the same.
  EXPECT_EQ(computation_of_kind("trials", 10, summary.dump()), parsed.computation);
  json bad = minimal();
  bad["store"] = "rows";
  auto errors = errors_of(bad);
  const SpecError* error = find_error(errors, "/store");
  ASSERT_TRUE(error);
  EXPECT_NE(error->message.find("must be one of"), std::string::npos) << error->message;
  EXPECT_NE(error->message.find("summary"), std::string::npos) << error->message;
  json stability{{"name", "s"}, {"model", "sdp"}, {"kind", "stability"}, {"store", "summary"}};
  errors = errors_of(stability);
  error = find_error(errors, "/store");
  ASSERT_TRUE(error);
  EXPECT_NE(error->message.find("only a trials experiment"), std::string::npos) << error->message;
}

TEST(ExperimentSpec, DefaultsAreASinglePointWithModelMdSettings) {
  const ExperimentSpec spec = parse_experiment(minimal());
  ASSERT_EQ(spec.point_count(), 1);
  EXPECT_TRUE(spec.axes.empty());
  EXPECT_EQ(spec.point(0).values, json::object());
  const core::PointSpec p = spec.point(0).point;
  EXPECT_EQ(p.trial.duration, 60.0);
  EXPECT_EQ(p.trial.dt, 0.01);
  EXPECT_EQ(p.trial.integrator, core::IntegratorKind::dopri5);
  EXPECT_EQ(spec.seed, 1u);
  EXPECT_EQ(spec.job_size, 0);
  EXPECT_EQ(p.model.speed, 4.3);
}

TEST(ExperimentSpec, TopLevelTrialFieldsReachEveryPoint) {
  json doc = minimal();
  doc.update(json{{"model", "bdp"},
                  {"duration", 10},
                  {"dt", 0.005},
                  {"integrator", "rk4"},
                  {"substeps", 4},
                  {"rtol", 1e-6},
                  {"atol", 1e-9},
                  {"seed", 42},
                  {"job_size", 5}});
  const ExperimentSpec spec = parse_experiment(doc);
  const core::PointSpec p = spec.point(0).point;
  EXPECT_EQ(p.model.kind, core::ModelKind::bdp);
  EXPECT_EQ(p.trial.duration, 10.0);
  EXPECT_EQ(p.trial.dt, 0.005);
  EXPECT_EQ(p.trial.integrator, core::IntegratorKind::rk4);
  EXPECT_EQ(p.trial.rk4_substeps, 4);
  EXPECT_EQ(p.trial.relative_tolerance, 1e-6);
  EXPECT_EQ(p.trial.absolute_tolerance, 1e-9);
  EXPECT_EQ(spec.seed, 42u);
  EXPECT_EQ(spec.job_size, 5);
}

// One bad document per row: the pointer the error must carry and a word of its message.
struct ErrorCase {
  std::string label;
  json document;
  std::string pointer;
  std::string message_part;
};

class SpecErrorIsReportedAt : public testing::TestWithParam<ErrorCase> {};

TEST_P(SpecErrorIsReportedAt, ItsJsonPointer) {
  const auto errors = errors_of(GetParam().document);
  const SpecError* error = find_error(errors, GetParam().pointer);
  ASSERT_NE(error, nullptr) << "errors were:\n" << describe(errors);
  EXPECT_NE(error->message.find(GetParam().message_part), std::string::npos) << error->message;
}

json with(json document, const json& patch) {
  document.update(patch);
  return document;
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, SpecErrorIsReportedAt,
    testing::Values(
        ErrorCase{"TrialsAsString", with(minimal(), {{"trials", "ten"}}), "/trials",
                  "must be an integer"},
        ErrorCase{"TrialsFractional", with(minimal(), {{"trials", 2.5}}), "/trials",
                  "must be an integer"},
        ErrorCase{"TrialsZero", with(minimal(), {{"trials", 0}}), "/trials", "[1, 100000]"},
        ErrorCase{"DurationAsBoolean", with(minimal(), {{"duration", true}}), "/duration",
                  "must be a number"},
        ErrorCase{"DtTooLarge", with(minimal(), {{"dt", 0.5}}), "/dt",
                  "dt = 0.5: must be in (0, 0.1]"},
        ErrorCase{"DurationShorterThanAnInterval", with(minimal(), {{"duration", 0.01}}),
                  "/duration", "control interval"},
        ErrorCase{"TooManyIntervals", with(minimal(), {{"duration", 3600}, {"dt", 1e-6}}), "/dt",
                  "control intervals"},
        ErrorCase{"UnknownTopLevelField", with(minimal(), {{"trails", 3}}), "/trails",
                  "did you mean \"trials\""},
        ErrorCase{"UnknownParameter", with(minimal(), {{"parameters", {{"nosie", 0.01}}}}),
                  "/parameters/nosie", "did you mean \"noise\""},
        ErrorCase{"ParametersNotAnObject", with(minimal(), {{"parameters", json::array()}}),
                  "/parameters", "must be an object"},
        ErrorCase{"ParameterOutOfRange", with(minimal(), {{"parameters", {{"speed", 25}}}}),
                  "/parameters/speed", "speed = 25: must be in (0, 20]"},
        ErrorCase{"ParameterWrongType", with(minimal(), {{"parameters", {{"speed", "fast"}}}}),
                  "/parameters/speed", "must be a number"},
        ErrorCase{"InvalidModel", with(minimal(), {{"model", "sdx"}}), "/model",
                  "\"sdp\", \"bdp\" or \"bikebot\""},
        ErrorCase{"InvalidIntegrator", with(minimal(), {{"integrator", "euler"}}), "/integrator",
                  "\"dopri5\" or \"rk4\""},
        ErrorCase{"InvalidCombine", with(minimal(), {{"combine", "zipp"}}), "/combine",
                  "\"grid\" or \"zip\""},
        ErrorCase{"InvalidEnumParameter", with(minimal(), {{"parameters", {{"damping", "over"}}}}),
                  "/parameters/damping", "\"literal\" or \"critical\""},
        ErrorCase{"LinspaceStartOutOfRange",
                  with(minimal(), {{"sweep", {{"speed_fraction", {{"linspace", {-1, 1.1, 13}}}}}}}),
                  "/sweep/speed_fraction/linspace/0", "speed_fraction = -1: must be in (0, 10]"},
        ErrorCase{"LinspaceCountZero",
                  with(minimal(), {{"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, 0}}}}}}}),
                  "/sweep/speed_fraction/linspace/2", "must be in [1, "},
        ErrorCase{
            "LinspaceCountFractional",
            with(minimal(), {{"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, 2.5}}}}}}}),
            "/sweep/speed_fraction/linspace/2", "must be an integer"},
        ErrorCase{"LinspaceWrongArity",
                  with(minimal(), {{"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1}}}}}}}),
                  "/sweep/speed_fraction/linspace", "[a, b, n]"},
        ErrorCase{"LogspaceThroughZero",
                  with(minimal(), {{"sweep", {{"noise_steer", {{"logspace", {0, 0.05, 11}}}}}}}),
                  "/sweep/noise_steer/logspace/0", "must be > 0"},
        ErrorCase{"UnknownGenerator",
                  with(minimal(), {{"sweep", {{"speed_fraction", {{"linspce", {0.9, 1.1, 3}}}}}}}),
                  "/sweep/speed_fraction/linspce", "did you mean \"linspace\""},
        ErrorCase{"GeneratorOverAChoice",
                  with(minimal(), {{"sweep", {{"damping", {{"linspace", {0, 1, 3}}}}}}}),
                  "/sweep/damping/linspace", "list the values"},
        ErrorCase{"ListValueWrongType",
                  with(minimal(), {{"sweep", {{"speed_fraction", {0.9, 1.0, "fast"}}}}}),
                  "/sweep/speed_fraction/2", "must be a number"},
        ErrorCase{"ListValueInvalidChoice",
                  with(minimal(), {{"sweep", {{"damping", {"literal", "critcal"}}}}}),
                  "/sweep/damping/1", "must be one of"},
        ErrorCase{"EmptyAxis", with(minimal(), {{"sweep", {{"speed_fraction", json::array()}}}}),
                  "/sweep/speed_fraction", "at least one value"},
        ErrorCase{"UnknownSweepParameter", with(minimal(), {{"sweep", {{"sped_fraction", {1.0}}}}}),
                  "/sweep/sped_fraction", "did you mean \"speed_fraction\""},
        ErrorCase{"AxisAlsoAParameter",
                  with(minimal(),
                       {{"parameters", {{"noise", 0.01}}}, {"sweep", {{"noise", {0.01, 0.02}}}}}),
                  "/sweep/noise", "give it in one place"},
        ErrorCase{
            "AxisGivenTwiceInArrayForm",
            with(minimal(), {{"sweep", json::array({{{"noise", {0.01}}}, {{"noise", {0.02}}}})}}),
            "/sweep/1/noise", "given twice"},
        ErrorCase{
            "ArrayFormElementWithTwoKeys",
            with(minimal(), {{"sweep", json::array({{{"noise", {0.01}}, {"speed", {4.0}}}})}}),
            "/sweep/0", "one key"},
        ErrorCase{"ZipLengthMismatch",
                  with(minimal(),
                       {{"combine", "zip"},
                        {"sweep", {{"noise", {0.01, 0.02}}, {"speed_fraction", {0.9, 1.0, 1.1}}}}}),
                  "/sweep", "noise has 2, speed_fraction has 3"},
        ErrorCase{
            "SweepTooLarge",
            with(minimal(), {{"trials", 100000},
                             {"sweep", {{"speed_fraction", {{"linspace", {0.5, 1.5, 101}}}}}}}),
            "/sweep",
            "101 points x 100000 trials = 10100000 trials: more than the limit "
            "max_results_per_experiment = "
            "10000000"},
        ErrorCase{"MissingName", json{{"model", "sdp"}, {"trials", 1}}, "/name", "missing"},
        ErrorCase{"MissingModel", json{{"name", "x"}, {"trials", 1}}, "/model", "missing"},
        ErrorCase{"MissingTrials", json{{"name", "x"}, {"model", "sdp"}}, "/trials", "missing"},
        ErrorCase{"EmptyName", with(minimal(), {{"name", ""}}), "/name", "non-empty"},
        ErrorCase{"NegativeSeed", with(minimal(), {{"seed", -1}}), "/seed", "must be in [0, "},
        ErrorCase{"NotAnObject", json::array(), "", "must be a JSON object"},
        ErrorCase{"SensorNoiseZero", with(minimal(), {{"parameters", {{"noise_sensor", 0}}}}),
                  "/parameters/noise_sensor", "must be in (0, 10]"}),
    [](const testing::TestParamInfo<ErrorCase>& info) { return info.param.label; });

TEST(ExperimentSpec, DelaysAndTheirCompensationAreAcceptedAndApplied) {
  const auto spec = parse_experiment(
      with(minimal(), {{"parameters", {{"motor_delay", 0.1}, {"delay_compensation", "predictive"}}},
                       {"sweep", {{"sensory_delay", {0, 0.05}}}}}));
  ASSERT_EQ(spec.point_count(), 2);
  EXPECT_EQ(spec.point(1).point.controller.ofc().motor_delay, 0.1);
  EXPECT_EQ(spec.point(1).point.controller.ofc().sensory_delay, 0.05);
  EXPECT_EQ(spec.point(1).point.controller.ofc().delay_compensation,
            core::DelayCompensation::predictive);
  EXPECT_EQ(spec.point(1).values, json({{"sensory_delay", 0.05}}));
}

TEST(ExperimentSpec, DelayOfMoreControlIntervalsThanTheLinesHoldIsRefusedAtItsField) {
  // 0.5 s at dt = 0.001 is 250 intervals of h = 0.002 s; the delay lines hold 100.
  const auto errors =
      errors_of(with(minimal(), {{"dt", 0.001}, {"parameters", {{"sensory_delay", 0.5}}}}));
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].pointer, "/parameters/sensory_delay") << describe(errors);
}

TEST(ExperimentSpec, UnknownDelayCompensationListsTheChoices) {
  const auto errors =
      errors_of(with(minimal(), {{"parameters", {{"delay_compensation", "smith"}}}}));
  ASSERT_EQ(errors.size(), 1u) << describe(errors);
  EXPECT_EQ(errors[0].pointer, "/parameters/delay_compensation");
  EXPECT_NE(errors[0].message.find("\"naive\""), std::string::npos) << errors[0].message;
}

TEST(ExperimentSpec, ZeroDelaysAreAcceptedAndStored) {
  const auto spec = parse_experiment(with(
      minimal(), {{"parameters", {{"motor_delay", 0}}}, {"sweep", {{"sensory_delay", {0.0}}}}}));
  EXPECT_EQ(spec.point(0).point.controller.ofc().motor_delay, 0.0);
  EXPECT_EQ(spec.point(0).values, json({{"sensory_delay", 0.0}}));
}

TEST(ExperimentSpec, DelayOutsideItsRangeIsAnOrdinaryRangeError) {
  const auto errors = errors_of(with(minimal(), {{"parameters", {{"motor_delay", 3}}}}));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "motor_delay = 3: must be in [0, 2]");
}

TEST(ExperimentSpec, EveryErrorIsCollectedNotOnlyTheFirst) {
  const json doc = {{"name", 5},
                    {"model", "sdx"},
                    {"trials", "ten"},
                    {"parameters", {{"nosie", 1}, {"speed", -1}}},
                    {"sweep", {{"speed_fraction", {{"linspace", {-1, 20, 3}}}}}},
                    {"extra", true}};
  const auto errors = errors_of(doc);
  for (const char* pointer :
       {"/name", "/model", "/trials", "/parameters/nosie", "/parameters/speed",
        "/sweep/speed_fraction/linspace/0", "/sweep/speed_fraction/linspace/1", "/extra"}) {
    EXPECT_NE(find_error(errors, pointer), nullptr) << pointer << "\n" << describe(errors);
  }
  EXPECT_EQ(errors.size(), 8u) << describe(errors);
}

TEST(ExperimentSpec, WhatListsEveryErrorOnItsOwnLine) {
  try {
    parse_experiment(json{{"name", "x"}, {"model", "sdx"}, {"trials", 0}});
    FAIL() << "no exception";
  } catch (const SpecInvalid& invalid) {
    const std::string what = invalid.what();
    EXPECT_NE(what.find("/model: model = \"sdx\": must be one of \"sdp\", \"bdp\" or \"bikebot\""),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("\n/trials: trials = 0: must be in [1, 100000]"), std::string::npos)
        << what;
  }
}

TEST(ExperimentSpec, SingleLargePointReportsTheLimitAtTrials) {
  SpecLimits limits;
  limits.max_results_per_experiment = 50;
  const auto errors = errors_of(with(minimal(), {{"trials", 51}}), limits);
  const SpecError* error = find_error(errors, "/trials");
  ASSERT_NE(error, nullptr) << describe(errors);
  EXPECT_NE(
      error->message.find(
          "1 points x 51 trials = 51 trials: more than the limit max_results_per_experiment = 50"),
      std::string::npos);
}

TEST(ExperimentSpec, TooManyPointsIsRefusedBeforeExpansion) {
  SpecLimits limits;
  limits.max_points = 1000;
  const auto errors =
      errors_of(with(minimal(), {{"sweep",
                                  {{"noise", {{"linspace", {0.01, 0.02, 100}}}},
                                   {"speed_fraction", {{"linspace", {0.5, 1.5, 100}}}}}}}),
                limits);
  const SpecError* error = find_error(errors, "/sweep");
  ASSERT_NE(error, nullptr) << describe(errors);
  EXPECT_NE(error->message.find("10000 points"), std::string::npos) << error->message;
}

TEST(ExperimentSpec, GridVariesTheFirstAxisSlowest) {
  const json sweep =
      json::array({{{"speed_fraction", {0.9, 1.1}}}, {{"noise", {0.01, 0.02, 0.03}}}});
  const auto spec = parse_experiment(with(minimal(), {{"sweep", sweep}}));
  ASSERT_EQ(spec.axes, (std::vector<std::string>{"speed_fraction", "noise"}));
  ASSERT_EQ(spec.point_count(), 6);
  const double expected[6][2] = {{0.9, 0.01}, {0.9, 0.02}, {0.9, 0.03},
                                 {1.1, 0.01}, {1.1, 0.02}, {1.1, 0.03}};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(spec.point(i).point.controller.speed_fraction, expected[i][0]) << i;
    EXPECT_EQ(spec.point(i).point.controller.noise.steer, expected[i][1]) << i;
    EXPECT_EQ(spec.point(i).values,
              json({{"speed_fraction", expected[i][0]}, {"noise", expected[i][1]}}));
  }
}

TEST(ExperimentSpec, ObjectFormCombinesAxesInNameOrder) {
  // nlohmann::json sorts object keys: noise comes before speed_fraction whatever the text.
  const auto spec = parse_spec_text(
                        R"({"name": "x", "model": "sdp", "trials": 1,
          "sweep": {"speed_fraction": [0.9, 1.1], "noise": [0.01, 0.02]}})")
                        .at(0);
  ASSERT_EQ(spec.axes, (std::vector<std::string>{"noise", "speed_fraction"}));
  EXPECT_EQ(spec.point(1).point.controller.noise.steer, 0.01);
  EXPECT_EQ(spec.point(1).point.controller.speed_fraction, 1.1);
}

TEST(ExperimentSpec, ZipPairsTheIthValuesOfEveryAxis) {
  const auto spec = parse_experiment(
      with(minimal(),
           {{"combine", "zip"},
            {"sweep",
             {{"noise", {0.01, 0.02, 0.03}}, {"speed_fraction", {{"linspace", {0.8, 1.2, 3}}}}}}}));
  ASSERT_EQ(spec.point_count(), 3);
  const double expected[3][2] = {{0.01, 0.8}, {0.02, 1.0}, {0.03, 1.2}};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(spec.point(i).point.controller.noise.sensor, expected[i][0]);
    EXPECT_NEAR(spec.point(i).point.controller.speed_fraction, expected[i][1], 1e-15);  // absolute
  }
  EXPECT_EQ(spec.point(2).point.controller.speed_fraction, 1.2);  // an end: exact
}

TEST(ExperimentSpec, ChoiceAxesSweepEnumOptions) {
  const auto spec =
      parse_experiment(with(minimal(), {{"sweep", {{"damping", {"literal", "critical"}}}}}));
  ASSERT_EQ(spec.point_count(), 2);
  EXPECT_EQ(spec.point(0).point.model.joints.damping, core::DampingConvention::literal);
  EXPECT_EQ(spec.point(1).point.model.joints.damping, core::DampingConvention::critical);
}

TEST(Linspace, EndsExactlyOnBothValues) {
  for (auto [a, b, n] :
       {std::tuple{0.9, 1.1, 13}, {0.1, 0.7, 7}, {1.0 / 3.0, 2.0 / 3.0, 10}, {5.0, -5.0, 4}}) {
    const auto values = linspace(a, b, n);
    ASSERT_EQ(values.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(values.front(), a);
    EXPECT_EQ(values.back(), b);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(values[i], a + (b - a) * i / (n - 1),
                  1e-15 * std::max(std::fabs(a), std::fabs(b)));
    }
  }
  EXPECT_EQ(linspace(0.3, 0.7, 1), std::vector<double>{0.3});
}

TEST(Logspace, RunsGeometricallyBetweenTheValuesThemselves) {
  const auto values = logspace(0.001, 0.05, 11);
  ASSERT_EQ(values.size(), 11u);
  EXPECT_EQ(values.front(), 0.001);
  EXPECT_EQ(values.back(), 0.05);
  const double ratio = std::pow(50.0, 0.1);
  for (std::size_t i = 1; i < values.size(); ++i) {
    EXPECT_NEAR(values[i] / values[i - 1], ratio, 1e-13);  // relative, as a ratio
  }
  EXPECT_EQ(logspace(2.0, 8.0, 1), std::vector<double>{2.0});
}

TEST(ExperimentSpec, LogspaceAxisSetsTheExactEnds) {
  const auto spec = parse_experiment(
      with(minimal(), {{"sweep", {{"noise", {{"logspace", {0.001, 0.05, 11}}}}}}}));
  ASSERT_EQ(spec.point_count(), 11);
  EXPECT_EQ(spec.point(0).point.controller.noise.hip, 0.001);
  EXPECT_EQ(spec.point(spec.point_count() - 1).point.controller.noise.hip, 0.05);
}

TEST(ExperimentSpec, SeparateNoiseParameterOverridesNoise) {
  const auto spec =
      parse_experiment(with(minimal(), {{"parameters", {{"noise", 0.02}, {"noise_hip", 0.5}}}}));
  const auto noise = spec.point(0).point.controller.noise;
  EXPECT_EQ(noise.steer, 0.02);
  EXPECT_EQ(noise.hip, 0.5);
  EXPECT_EQ(noise.sensor, 0.02);
}

TEST(ExperimentSpec, BaseNoisePartOverridesASweptNoise) {
  const auto spec = parse_experiment(with(
      minimal(), {{"parameters", {{"noise_steer", 0.0}}}, {"sweep", {{"noise", {0.01, 0.03}}}}}));
  for (std::int64_t i = 0; i < spec.point_count(); ++i)
    EXPECT_EQ(spec.point(i).point.controller.noise.steer, 0.0);
  EXPECT_EQ(spec.point(1).point.controller.noise.hip, 0.03);
  EXPECT_EQ(spec.point(1).point.controller.noise.sensor, 0.03);
}

TEST(ParseSpecText, SeveralExperimentsPrefixTheirPointers) {
  const std::string text = R"({"experiments": [
      {"name": "a", "model": "sdp", "trials": 1},
      {"name": "b", "model": "sdp", "trials": "ten", "parameters": {"nosie": 1}}]})";
  try {
    parse_spec_text(text);
    FAIL() << "no exception";
  } catch (const SpecInvalid& invalid) {
    ASSERT_EQ(invalid.errors().size(), 2u) << describe(invalid.errors());
    EXPECT_EQ(invalid.errors()[0].pointer, "/experiments/1/trials");
    EXPECT_EQ(invalid.errors()[1].pointer, "/experiments/1/parameters/nosie");
  }
}

TEST(ParseSpecText, SeveralValidExperimentsParseInOrder) {
  const auto specs = parse_spec_text(R"({"experiments": [
      {"name": "a", "model": "sdp", "trials": 1}, {"name": "b", "model": "bdp", "trials": 2}]})");
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].name, "a");
  EXPECT_EQ(specs[1].point(0).point.model.kind, core::ModelKind::bdp);
}

TEST(ParseSpecText, UnknownFieldBesideExperimentsIsReported) {
  try {
    parse_spec_text(
        R"({"experiments": [{"name": "a", "model": "sdp", "trials": 1}], "trials": 3})");
    FAIL() << "no exception";
  } catch (const SpecInvalid& invalid) {
    ASSERT_EQ(invalid.errors().size(), 1u);
    EXPECT_EQ(invalid.errors()[0].pointer, "/trials");
  }
}

TEST(ParseSpecText, EmptyExperimentsListIsReported) {
  try {
    parse_spec_text(R"({"experiments": []})");
    FAIL() << "no exception";
  } catch (const SpecInvalid& invalid) {
    EXPECT_EQ(invalid.errors().at(0).pointer, "/experiments");
  }
}

TEST(ParseSpecText, MalformedJsonIsReportedAtTheFieldBeingReadWithTheParsersPosition) {
  try {
    parse_spec_text("{\"name\": \"x\",\n \"trials\": }");
    FAIL() << "no exception";
  } catch (const SpecInvalid& invalid) {
    ASSERT_EQ(invalid.errors().size(), 1u);
    EXPECT_EQ(invalid.errors()[0].pointer, "/trials");
    EXPECT_NE(invalid.errors()[0].message.find("malformed JSON"), std::string::npos);
    EXPECT_NE(invalid.errors()[0].message.find("line 2"), std::string::npos)
        << invalid.errors()[0].message;
  }
}

TEST(ParseSpecText, SpecInvalidIsAnInvalidArgumentSoTheCliExitsTwo) {
  EXPECT_THROW(parse_spec_text("[1, 2"), std::invalid_argument);
}

TEST(SpecHash, IsFnv1aOfTheCanonicalDump) {
  EXPECT_EQ(fnv1a_hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a_hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(spec_hash(minimal()), fnv1a_hex(minimal().dump()));
}

TEST(SpecHash, DoesNotDependOnKeyOrderOrWhitespaceOfTheText) {
  const auto a = parse_spec_text(R"({"name": "x", "model": "sdp", "trials": 3})").at(0);
  const auto b = parse_spec_text("{\"trials\":3,\n\"model\":\"sdp\",  \"name\":\"x\"}").at(0);
  EXPECT_EQ(a.hash, b.hash);
  const auto c = parse_spec_text(R"({"name": "x", "model": "sdp", "trials": 4})").at(0);
  EXPECT_NE(a.hash, c.hash);
}

// The registry's point parameters in its order: first those of the points table's columns of
// schema version 5 in their order (which applies "noise" before the noise_* and "subject"
// before its values); a parameter added since comes after them.
TEST(PointParameterNames, StartWithTheColumnsOfSchemaVersion5InTheirOrder) {
  const std::vector<std::string> version5 = {"speed",
                                             "gravity",
                                             "damping",
                                             "damping_ratio",
                                             "time_constant",
                                             "hip_torque",
                                             "slip_angle",
                                             "noise",
                                             "noise_steer",
                                             "noise_hip",
                                             "noise_sensor",
                                             "motor_fraction",
                                             "sensor_fraction",
                                             "speed_fraction",
                                             "kalman",
                                             "noise_model",
                                             "motor_delay",
                                             "sensory_delay",
                                             "delay_compensation",
                                             "controller",
                                             "subject",
                                             "kh0",
                                             "kh1",
                                             "kh2",
                                             "kh3",
                                             "kh4",
                                             "kb1",
                                             "kb2",
                                             "kb3",
                                             "kb4",
                                             "tau1",
                                             "tau2",
                                             "tau3",
                                             "tau4",
                                             "cost_steer",
                                             "cost_upper_body",
                                             "effort_steer",
                                             "effort_hip",
                                             "max_curvature",
                                             "max_steer_angle"};
  const std::vector<std::string>& names = point_parameter_names();
  ASSERT_GE(names.size(), version5.size());
  EXPECT_EQ(std::vector<std::string>(names.begin(),
                                     names.begin() + static_cast<std::ptrdiff_t>(version5.size())),
            version5);
}

}  // namespace
}  // namespace bikeofc::spec

namespace bikeofc::spec {
namespace {

// The core's FieldErrors (core::validate, authoritative for ranges) land on the pointer of
// the place in the document that set the value.
TEST(MapFieldErrors, PointsAtTheAxisValueParameterOrTopLevelField) {
  const nlohmann::json document = nlohmann::json::parse(R"({"name": "x", "model": "sdp",
      "trials": 1, "dt": 0.01, "parameters": {"speed": 4.0, "noise": 0.02},
      "sweep": [{"speed_fraction": [0.9, 1.1]}, {"motor_fraction": {"linspace": [1, 2, 3]}}]})");
  const ExperimentSpec spec = parse_experiment(document);
  const SweepPoint point = spec.point(4);  // speed_fraction 1.1, motor_fraction 1.5
  const std::vector<core::FieldError> errors = {{"speed_fraction", "a"},
                                                {"motor_fraction", "b"},
                                                {"speed", "c"},
                                                {"noise_hip", "d"},
                                                {"dt", "e"},
                                                {"substeps", "f"},
                                                {"gravity", "g"}};
  const auto mapped = map_field_errors(errors, document, point);
  ASSERT_EQ(mapped.size(), errors.size());
  EXPECT_EQ(mapped[0].pointer, "/sweep/0/speed_fraction/1");
  EXPECT_EQ(mapped[1].pointer, "/sweep/1/motor_fraction/linspace");
  EXPECT_EQ(mapped[2].pointer, "/parameters/speed");
  EXPECT_EQ(mapped[3].pointer, "/parameters/noise");
  EXPECT_EQ(mapped[4].pointer, "/dt");
  EXPECT_EQ(mapped[5].pointer, "/substeps");
  EXPECT_EQ(mapped[6].pointer, "/parameters/gravity");
  EXPECT_EQ(mapped[0].message, "a");
}

TEST(MapFieldErrors, NoisePartOfASweptNoisePointsAtTheNoiseAxis) {
  const nlohmann::json document = nlohmann::json::parse(
      R"({"name": "x", "model": "sdp", "trials": 1, "sweep": {"noise": [0.01, 0.02]}})");
  const ExperimentSpec spec = parse_experiment(document);
  const auto mapped = map_field_errors({{"noise_sensor", "m"}}, document, spec.point(1));
  ASSERT_EQ(mapped.size(), 1u);
  EXPECT_EQ(mapped[0].pointer, "/sweep/noise/1");
}

}  // namespace
}  // namespace bikeofc::spec
