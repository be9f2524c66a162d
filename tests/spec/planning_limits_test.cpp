// Admission of adaptive experiments (issue 28): what planning a threshold or boundary
// experiment's rounds costs the coordinator is estimated from the spec
// (spec/planning_cost.hpp) and a spec over SpecLimits::max_planning_bytes or
// max_planning_evaluations is refused at submission, naming the limit, before the
// coordinator could run out of memory on it at acceptance and at every restart.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/spec/planning_cost.hpp"
#include "spec_errors.hpp"

namespace bikeofc::spec {
namespace {

using nlohmann::json;
using spec_test::errors_of;

json threshold_spec(json prior, int grid_points, int levels = 41) {
  json document{{"name", "t"},
                {"kind", "threshold"},
                {"model", "sdp"},
                {"threshold",
                 {{"stimulus", "noise"},
                  {"range", {0.002, 0.1}},
                  {"scale", "log"},
                  {"levels", levels},
                  {"target", 0.5},
                  {"trial_budget", 64},
                  {"round_size", 32},
                  {"prior", std::move(prior)}}}};
  if (grid_points > 1)
    document["sweep"] = {{"speed_fraction", {{"linspace", {0.9, 1.1, grid_points}}}}};
  return document;
}

std::string messages(const std::vector<SpecError>& errors) {
  std::string text;
  for (const auto& error : errors) text += error.pointer + ": " + error.message + "\n";
  return text;
}

TEST(PlanningLimits, DefaultsAreTheDocumentedOnes) {
  const SpecLimits limits;
  EXPECT_EQ(limits.max_planning_bytes, std::int64_t{1} << 30);
  EXPECT_EQ(limits.max_planning_evaluations, 20'000'000'000);
}

// The review's OOM class: a short spec of one threshold whose prior grid is at its bounds
// (2000 x 200 x 20 = 8 million grid points, 41 levels: a model grid of 7.9 GB).
TEST(PlanningLimits, APriorGridAtItsBoundsIsRefusedNamingTheLimit) {
  const json document =
      threshold_spec({{"threshold_points", 2000}, {"slope_points", 200}, {"lapse_points", 20}}, 1);
  EXPECT_LT(document.dump().size(), 400u);
  const auto errors = errors_of(document);
  ASSERT_FALSE(errors.empty());
  const std::string text = messages(errors);
  EXPECT_NE(text.find("/threshold/prior: planning its thresholds x levels x prior grid points "
                      "needs about "),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("more than the limit max_planning_bytes = 1073741824"), std::string::npos)
      << text;
}

// The review's second case: 3,000 thresholds of the default prior (201 x 64 x 3) reached
// 1,954 MB; estimated at 1.85 GB, refused.
TEST(PlanningLimits, ThreeThousandThresholdsOfTheDefaultPriorAreRefused) {
  const json document = threshold_spec(json::object(), 3000);
  SpecLimits generous;
  generous.max_planning_bytes = std::int64_t{1} << 40;
  generous.max_planning_evaluations = std::int64_t{1} << 60;
  const ExperimentSpec accepted = parse_experiment(document, generous);
  EXPECT_EQ(accepted.point_count(), 3000 * 41);
  const PlanningCost cost = planning_cost(accepted.computation, accepted.point_count());
  EXPECT_GT(cost.bytes, 3000LL * 201 * 64 * 3 * 16);  // the posteriors alone
  EXPECT_LT(cost.bytes, 2LL << 30);
  const std::string text = messages(errors_of(document));
  EXPECT_NE(text.find("max_planning_bytes = 1073741824"), std::string::npos) << text;
}

TEST(PlanningLimits, ASpecJustUnderTheLimitIsAccepted) {
  // 2000 x 100 x 3 grid points and 61 levels: a model grid of 838 MiB, 856 MiB in all, just
  // under 1 GiB.
  const json prior{{"threshold_points", 2000}, {"slope_points", 100}, {"lapse_points", 3}};
  const ExperimentSpec accepted = parse_experiment(threshold_spec(prior, 1, 61));
  const PlanningCost cost = planning_cost(accepted.computation, accepted.point_count());
  EXPECT_GT(cost.bytes, 850LL << 20);
  EXPECT_LT(cost.bytes, 1LL << 30);
  // Twenty more levels are over it.
  const std::string text = messages(errors_of(threshold_spec(prior, 1, 81)));
  EXPECT_NE(text.find("max_planning_bytes = 1073741824"), std::string::npos) << text;
}

TEST(PlanningLimits, ARoundOverTheEvaluationLimitIsRefusedNamingIt) {
  const json document = threshold_spec(json::object(), 40);
  EXPECT_TRUE(errors_of(document).empty());
  SpecLimits limits;
  limits.max_planning_evaluations = 1'000'000'000;  // 40 x 32 x 41 x 38,592 = 2.0e9
  const std::string text = messages(errors_of(document, limits));
  EXPECT_NE(text.find("grid evaluations: more than the limit max_planning_evaluations = "
                      "1000000000"),
            std::string::npos)
      << text;
}

TEST(PlanningLimits, SweepsCostNoPlanning) {
  const ExperimentSpec sweep =
      parse_experiment(json{{"name", "s"},
                            {"model", "sdp"},
                            {"trials", 10},
                            {"sweep", {{"speed_fraction", {{"linspace", {0.9, 1.1, 1000}}}}}}});
  const PlanningCost cost = planning_cost(sweep.computation, sweep.point_count());
  EXPECT_EQ(cost.bytes, 0);
  EXPECT_EQ(cost.evaluations, 0);
}

}  // namespace
}  // namespace bikeofc::spec
