// Specs of [W]'s PD rider ("controller": "pd_delay", "subject", kh*/kb*/tau*) and of
// stability experiments ("kind": "stability").

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bikeofc/core/pd_rider.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "spec_errors.hpp"

namespace bikeofc::spec {
namespace {

using nlohmann::json;

using spec_test::errors_of;

json rider_spec() {
  return json{{"name", "rider"},
              {"model", "sdp"},
              {"trials", 2},
              {"parameters", {{"controller", "pd_delay"}, {"subject", "C"}, {"speed", 2.0}}}};
}

TEST(PdRiderSpec, SubjectSetsEveryGainAndDelayAndExplicitValuesOverrideIt) {
  json document = rider_spec();
  document["sweep"] = {{"kb2", {1.0, 5.0}}};
  const ExperimentSpec spec = parse_experiment(document);
  ASSERT_EQ(spec.point_count(), 2);
  const core::PdRider c = core::wang_yi_liu_subject(core::RiderSubject::C);
  for (std::int64_t index = 0; index < spec.point_count(); ++index) {
    const SweepPoint point = spec.point(index);
    const core::PdRider& rider = point.point.controller.pd_rider().rider;
    EXPECT_EQ(point.point.controller.kind(), core::ControllerKind::pd_delay);
    EXPECT_EQ(rider.gains.kb1, c.gains.kb1);
    EXPECT_EQ(rider.gains.kh3, c.gains.kh3);
    EXPECT_EQ(rider.delays.tau3, c.delays.tau3);
  }
  EXPECT_EQ(spec.point(0).point.controller.pd_rider().rider.gains.kb2, 1.0);
  EXPECT_EQ(spec.point(1).point.controller.pd_rider().rider.gains.kb2, 5.0);
}

TEST(PdRiderSpec, SubjectsCanBeASweepAxisAndTheRiderRoundTripsThroughPointJson) {
  json document = rider_spec();
  document["parameters"].erase("subject");
  document["sweep"] = {{"subject", {"A", "B", "C", "D", "E"}}};
  const ExperimentSpec spec = parse_experiment(document);
  ASSERT_EQ(spec.point_count(), 5);
  for (std::size_t i = 0; i < 5; ++i) {
    const core::PointSpec point = spec.point(i).point;
    EXPECT_EQ(core::matching_subject(point.controller.pd_rider().rider), core::rider_subjects[i]);
    const core::PointSpec back = point_from_json(point_to_json(point));
    EXPECT_EQ(core::matching_subject(back.controller.pd_rider().rider), core::rider_subjects[i]);
    EXPECT_EQ(back.controller.kind(), core::ControllerKind::pd_delay);
    EXPECT_EQ(back.controller.pd_rider().rider.gains.kb4,
              point.controller.pd_rider().rider.gains.kb4);
  }
}

TEST(PdRiderSpec, BadRiderValuesNameTheirFieldAndRange) {
  json document = rider_spec();
  document["parameters"]["tau4"] = 3.0;
  document["parameters"]["subject"] = "F";
  const std::vector<SpecError> errors = errors_of(document);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].pointer, "/parameters/subject");
  EXPECT_NE(
      errors[0].message.find(
          "\"A\", \"B\", \"C\", \"D\", \"E\", \"mean\", \"mean-sd\", \"mean+sd\" or \"custom\""),
      std::string::npos)
      << errors[0].message;
  EXPECT_EQ(errors[1].pointer, "/parameters/tau4");
  EXPECT_NE(errors[1].message.find("[0, 2]"), std::string::npos) << errors[1].message;
  document = rider_spec();
  document["model"] = "bdp";
  const std::vector<SpecError> bdp = errors_of(document);
  ASSERT_EQ(bdp.size(), 1u);
  EXPECT_EQ(bdp[0].pointer, "/parameters/controller");
  EXPECT_NE(bdp[0].message.find("needs model \"sdp\""), std::string::npos) << bdp[0].message;
}

TEST(StabilitySpec, HasOneAnalysisPerPointAndNeedsNoTrials) {
  json document = rider_spec();
  document.erase("trials");
  document["kind"] = "stability";
  document["sweep"] = {{"kb1", {{"linspace", {5, 15, 3}}}}, {"kb2", {1.0, 3.0}}};
  const ExperimentSpec spec = parse_experiment(document);
  // No trial count: six analyses, not six points of one trial each.
  EXPECT_EQ(spec.computation, Computation{StabilityComputation{}});
  EXPECT_EQ(trials_per_point(spec.computation), std::nullopt);
  EXPECT_EQ(spec.results_total(), 6);
  EXPECT_STREQ(results_noun(spec.computation), "analyses");
  document["trials"] = 1;  // accepted, and means nothing more
  EXPECT_EQ(parse_experiment(document).computation, Computation{StabilityComputation{}});
  EXPECT_EQ(parse_experiment(document).results_total(), 6);
  const ExperimentSpec trials = parse_experiment(rider_spec());
  ASSERT_TRUE(std::holds_alternative<TrialsComputation>(trials.computation));
  EXPECT_EQ(trials_per_point(trials.computation), rider_spec().at("trials").get<std::int64_t>());
  EXPECT_STREQ(results_noun(trials.computation), "trials");
}

TEST(StabilitySpec, RefusesTrialsAndUnknownKinds) {
  json document = rider_spec();
  document["kind"] = "stability";
  document["trials"] = 100;
  std::vector<SpecError> errors = errors_of(document);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/trials");
  EXPECT_NE(errors[0].message.find("one analysis per point"), std::string::npos)
      << errors[0].message;
  document["trials"] = 1;
  document["kind"] = "simulation";
  errors = errors_of(document);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/kind");
  // Every kind is named, in the kinds' order: "\"trials\", \"stability\", ... or \"...\"".
  std::string kinds;
  const std::vector<std::string_view>& names = kind_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) kinds += i + 1 == names.size() ? " or " : ", ";
    kinds += "\"" + std::string(names[i]) + "\"";
  }
  EXPECT_NE(errors[0].message.find(kinds), std::string::npos) << errors[0].message;
  // Without a kind, trials stay required.
  document.erase("kind");
  document.erase("trials");
  errors = errors_of(document);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/trials");
}

TEST(BikebotSpec, TrialsOfTheRiderOnTheBikebotTakeItsGeometryAndRoundTrip) {
  json document = rider_spec();
  document["model"] = "bikebot";
  document["parameters"]["bikebot_trail"] = -0.08;
  document["sweep"] = {{"bikebot_upper_cog", {0.3, 0.45}}};
  const ExperimentSpec spec = parse_experiment(document);
  ASSERT_EQ(spec.point_count(), 2);
  const core::PointSpec point = spec.point(1).point;
  EXPECT_EQ(point.model.kind, core::ModelKind::bikebot);
  EXPECT_EQ(point.model.bikebot.trail, -0.08);
  EXPECT_EQ(point.model.bikebot.upper_cog, 0.45);
  const core::PointSpec back = point_from_json(point_to_json(point));
  EXPECT_EQ(back.model.kind, core::ModelKind::bikebot);
  EXPECT_EQ(back.model.bikebot.trail, -0.08);
  EXPECT_EQ(back.model.bikebot.upper_cog, 0.45);
}

TEST(BikebotSpec, StabilityIsAcceptedAndTheOfcRefusedSayingWhy) {
  json document = rider_spec();
  document["model"] = "bikebot";
  document.erase("trials");
  document["kind"] = "stability";
  std::vector<SpecError> errors = errors_of(document);
  EXPECT_TRUE(errors.empty()) << errors.front().message;
  document = rider_spec();
  document["model"] = "bikebot";
  document["parameters"] = {{"speed", 2.0}};  // the default controller, ofc
  errors = errors_of(document);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("model = bikebot: needs controller \"pd_delay\""),
            std::string::npos)
      << errors[0].message;
}

}  // namespace
}  // namespace bikeofc::spec
