// The controller's law decides which parameters a point has (core::Parameter::controller_only):
// a spec that gives a parameter of the other controller is refused at that parameter, whether
// the controller is fixed or a sweep axis.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bikeofc/spec/experiment_spec.hpp"
#include "spec_errors.hpp"

namespace bikeofc::spec {
namespace {

using nlohmann::json;

using spec_test::errors_of;

json experiment(json parameters, json sweep = json::object()) {
  return json{{"name", "controllers"},
              {"model", "sdp"},
              {"trials", 1},
              {"parameters", std::move(parameters)},
              {"sweep", std::move(sweep)}};
}

TEST(ControllerParameters, AnOfcParameterOfAPdRiderExperimentIsRefusedAtItsPointer) {
  const auto errors = errors_of(experiment({{"controller", "pd_delay"}, {"motor_fraction", 2}}));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/parameters/motor_fraction");
  EXPECT_EQ(errors[0].message,
            "motor_fraction: applies to controller \"ofc\" only, and the experiment's controller "
            "is \"pd_delay\"");
}

TEST(ControllerParameters, ARiderParameterOfTheDefaultOfcIsRefused) {
  const auto errors = errors_of(experiment(json::object(), {{"kb2", {1.0, 2.0}}}));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/sweep/kb2");
  EXPECT_NE(errors[0].message.find("applies to controller \"pd_delay\" only, and the "
                                   "experiment's controller is \"ofc\""),
            std::string::npos)
      << errors[0].message;
  // The subject shorthand sets the rider's values: a rider parameter too.
  EXPECT_EQ(errors_of(experiment({{"subject", "B"}})).size(), 1u);
}

TEST(ControllerParameters, ASweptControllerAllowsOnlyTheParametersEveryControllerHas) {
  const auto errors = errors_of(
      experiment({{"delay_compensation", "predictive"}}, {{"controller", {"ofc", "pd_delay"}}}));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/parameters/delay_compensation");
  EXPECT_NE(errors[0].message.find("the sweep axis controller has \"pd_delay\""), std::string::npos)
      << errors[0].message;
  // What both have (noise, speed_fraction, noise_model) is fine, and each point gets its law.
  const ExperimentSpec spec = parse_experiment(experiment(
      {{"noise", 0.02}, {"speed_fraction", 0.9}}, {{"controller", {"ofc", "pd_delay"}}}));
  EXPECT_EQ(spec.point(0).point.controller.kind(), core::ControllerKind::ofc);
  EXPECT_EQ(spec.point(1).point.controller.kind(), core::ControllerKind::pd_delay);
  EXPECT_EQ(spec.point(1).point.controller.speed_fraction, 0.9);
}

}  // namespace
}  // namespace bikeofc::spec
