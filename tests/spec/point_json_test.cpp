// The point JSON a job carries to a worker: point_from_json(point_to_json(p)) == p, bit for bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::spec {
namespace {

using nlohmann::json;

std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

// Every field the point JSON carries, compared by bits (dump() writes every field, and
// writes the shortest decimal that parses back to the same double).
void expect_same_bits(const core::PointSpec& a, const core::PointSpec& b) {
  EXPECT_EQ(point_to_json(a).dump(), point_to_json(b).dump());
  EXPECT_EQ(bits(a.controller.speed_fraction), bits(b.controller.speed_fraction));
  EXPECT_EQ(bits(a.controller.noise.steer), bits(b.controller.noise.steer));
  EXPECT_EQ(bits(a.controller.noise.hip), bits(b.controller.noise.hip));
  EXPECT_EQ(bits(a.controller.noise.sensor), bits(b.controller.noise.sensor));
  EXPECT_EQ(bits(a.model.speed), bits(b.model.speed));
  EXPECT_EQ(bits(a.trial.dt), bits(b.trial.dt));
  EXPECT_EQ(bits(a.trial.duration), bits(b.trial.duration));
  EXPECT_EQ(bits(a.model.sdp.wheelbase), bits(b.model.sdp.wheelbase));
  EXPECT_EQ(bits(a.model.bdp.bicycle.lambda), bits(b.model.bdp.bicycle.lambda));
  ASSERT_EQ(a.controller.kind(), b.controller.kind());
  if (a.controller.kind() == core::ControllerKind::ofc) {
    EXPECT_EQ(bits(a.controller.ofc().cost.cog_lower), bits(b.controller.ofc().cost.cog_lower));
  }
}

TEST(PointJson, DefaultPointRoundTripsBitForBit) {
  const core::PointSpec point;
  expect_same_bits(point_from_json(point_to_json(point)), point);
  EXPECT_FALSE(point_to_json(point).contains("constants"));
}

// Every value of the registry (each point parameter and top-level field) survives the trip,
// each set alone to a value other than its default, and all of them at once, for a point of
// each controller (with the parameters its law has).
TEST(PointJson, EveryRegistryParameterRoundTripsBitForBit) {
  for (const core::ControllerKind controller :
       {core::ControllerKind::ofc, core::ControllerKind::pd_delay}) {
    core::PointSpec all;
    all.controller.set_kind(controller);
    for (const core::Parameter& parameter : core::parameters()) {
      if (parameter.shorthand || parameter.name == "controller" || !parameter.applies_to(all))
        continue;
      core::PointSpec point = all;
      if (!parameter.is_numeric()) {
        // The first other choice that the point's controller allows (a model: not every
        // model takes both controllers).
        for (auto choice : parameter.choices) {
          if (choice == parameter.get_choice(point)) continue;
          core::PointSpec candidate = point;
          parameter.set_choice(candidate, choice);
          if (!core::validate(candidate).empty()) continue;
          point = candidate;
          break;
        }
      } else {
        const core::Range& range = parameter.range;
        const double value =
            parameter.type == core::ParameterType::integer
                ? range.low + 1
                : range.low +
                      (std::min(range.high, 2.0 * std::fabs(range.low) + 1.0) - range.low) / 3.0;
        parameter.set_number(point, value);
      }
      ASSERT_TRUE(core::validate(point).empty()) << parameter.name;
      const core::PointSpec back = point_from_json(point_to_json(point));
      for (const core::Parameter& each : core::parameters()) {
        ASSERT_EQ(each.applies_to(back), each.applies_to(point)) << each.name;
        if (!each.applies_to(point)) continue;
        if (each.is_numeric()) {
          EXPECT_EQ(bits(each.get_number(back)), bits(each.get_number(point)))
              << parameter.name << ": " << each.name;
        } else {
          EXPECT_EQ(each.get_choice(back), each.get_choice(point))
              << parameter.name << ": " << each.name;
        }
      }
      all = point;
    }
    expect_same_bits(point_from_json(point_to_json(all)), all);
  }
}

// A point carries exactly the parameters of its controller's law: the PD rider's point JSON
// has no learned-noise fraction, and an OFC parameter in a PD rider's point is refused by name.
TEST(PointJson, APointCarriesOnlyItsControllersParameters) {
  core::PointSpec rider;
  rider.controller.set_kind(core::ControllerKind::pd_delay);
  const json encoded = point_to_json(rider);
  EXPECT_TRUE(encoded.contains("kb2"));
  EXPECT_FALSE(encoded.contains("motor_fraction"));
  EXPECT_FALSE(encoded.contains("delay_compensation"));
  EXPECT_FALSE(point_to_json(core::PointSpec{}).contains("kb2"));
  json wrong = encoded;
  wrong["motor_fraction"] = 2.0;
  try {
    point_from_json(wrong);
    FAIL() << "an OFC parameter in a PD rider's point was accepted";
  } catch (const SpecInvalid& invalid) {
    ASSERT_EQ(invalid.errors().size(), 1u);
    EXPECT_EQ(invalid.errors()[0].pointer, "/motor_fraction");
    EXPECT_NE(invalid.errors()[0].message.find("applies to controller \"ofc\" only"),
              std::string::npos)
        << invalid.errors()[0].message;
  }
}

TEST(PointJson, AwkwardDoublesRoundTripBitForBit) {
  core::PointSpec point;
  point.controller.speed_fraction = 0.1 + 0.2;  // 0.30000000000000004
  point.controller.noise.steer = 1.0 / 3.0;
  point.controller.noise.hip = std::nextafter(0.015, 1.0);
  point.controller.noise.sensor = 2.0 / 3.0;
  point.controller.ofc().motor_fraction = 1e-300;
  point.controller.ofc().sensor_fraction = 999.9999999999999;
  point.model.speed = 4.3 * (1.0 + 1e-16);
  point.model.gravity = std::nextafter(9.81, 0.0);
  point.model.joints.time_constant = 0.33 * 3.0 / 3.0;
  point.trial.dt = 0.01 / 3.0;
  point.trial.duration = 0.1 * 3.0;
  point.trial.max_curvature = 0.3969 + 1e-17;
  point.controller.ofc().cost.steer = 0.0;
  point.controller.ofc().cost.upper_body = -0.0;  // the sign of zero survives too
  const core::PointSpec back = point_from_json(point_to_json(point));
  expect_same_bits(back, point);
  EXPECT_EQ(bits(back.controller.speed_fraction), bits(0.1 + 0.2));
  EXPECT_EQ(bits(back.controller.noise.steer), bits(1.0 / 3.0));
  EXPECT_EQ(bits(back.controller.ofc().cost.upper_body), bits(-0.0));
  // Through text, as it travels: the same.
  expect_same_bits(point_from_json(json::parse(point_to_json(point).dump())), point);
}

TEST(PointJson, EnumsAndIntegersRoundTrip) {
  core::PointSpec point;
  point.model.kind = core::ModelKind::bdp;
  point.model.joints.damping = core::DampingConvention::critical;
  point.model.hip_torque = core::HipTorqueForm::upper_body;
  point.model.slip_angle = core::SlipAngleForm::exact;
  point.controller.ofc().kalman_form = core::KalmanForm::current;
  point.controller.noise_model = core::NoiseModel::white;
  point.trial.integrator = core::IntegratorKind::rk4;
  point.trial.rk4_substeps = 7;
  const core::PointSpec back = point_from_json(point_to_json(point));
  EXPECT_EQ(back.model.kind, core::ModelKind::bdp);
  EXPECT_EQ(back.model.joints.damping, core::DampingConvention::critical);
  EXPECT_EQ(back.model.hip_torque, core::HipTorqueForm::upper_body);
  EXPECT_EQ(back.model.slip_angle, core::SlipAngleForm::exact);
  EXPECT_EQ(back.controller.ofc().kalman_form, core::KalmanForm::current);
  EXPECT_EQ(back.controller.noise_model, core::NoiseModel::white);
  EXPECT_EQ(back.trial.integrator, core::IntegratorKind::rk4);
  EXPECT_EQ(back.trial.rk4_substeps, 7);
}

TEST(PointJson, ConstantsNoSpecSetsRoundTripWhenChanged) {
  core::PointSpec point;
  point.model.sdp.wheelbase = 1.0 / 7.0;
  point.model.bdp.bicycle.lambda = 0.1 + 0.2;
  point.model.bdp.upper_mass = 50.5;
  point.controller.ofc().cost.cog_lower = 0.8;
  const json encoded = point_to_json(point);
  ASSERT_TRUE(encoded.contains("constants"));
  expect_same_bits(point_from_json(encoded), point);
}

TEST(PointJson, EveryPointOfASpecRoundTrips) {
  const auto spec = parse_experiment(json::parse(R"({"name": "x", "model": "sdp", "trials": 1,
      "sweep": [{"speed_fraction": {"linspace": [0.9, 1.1, 13]}},
                {"noise": {"logspace": [0.001, 0.05, 11]}}]})"));
  for (std::int64_t index = 0; index < spec.point_count(); ++index) {
    const SweepPoint point = spec.point(index);
    expect_same_bits(point_from_json(point_to_json(point.point)), point.point);
  }
}

TEST(PointJson, UnknownFieldIsRefusedAtItsPointer) {
  json encoded = point_to_json(core::PointSpec{});
  encoded["nosie"] = 1;
  encoded["constants"] = {{"sdp", {{"wheelbse", 1.0}}}};
  try {
    point_from_json(encoded);
    FAIL() << "no exception";
  } catch (const SpecInvalid& invalid) {
    ASSERT_EQ(invalid.errors().size(), 2u) << invalid.what();
    EXPECT_EQ(invalid.errors()[0].pointer, "/nosie");
    EXPECT_EQ(invalid.errors()[1].pointer, "/constants/sdp/wheelbse");
  }
}

TEST(PointJson, WrongTypeAndOutOfRangeAreRefused) {
  json encoded = point_to_json(core::PointSpec{});
  encoded["speed_fraction"] = "fast";
  encoded["dt"] = 1.0;
  try {
    point_from_json(encoded);
    FAIL() << "no exception";
  } catch (const SpecInvalid& invalid) {
    ASSERT_EQ(invalid.errors().size(), 2u) << invalid.what();
    EXPECT_EQ(invalid.errors()[0].pointer, "/dt");
    EXPECT_EQ(invalid.errors()[1].pointer, "/speed_fraction");
  }
}

TEST(PointJson, DelaysTravelWithThePointAndAreRangeCheckedAsInASpec) {
  core::PointSpec delayed;
  delayed.controller.ofc().motor_delay = 0.1;
  delayed.controller.ofc().sensory_delay = 0.04;
  delayed.controller.ofc().delay_compensation = core::DelayCompensation::predictive;
  const core::PointSpec decoded = point_from_json(point_to_json(delayed));
  EXPECT_EQ(decoded.controller.ofc().motor_delay, 0.1);
  EXPECT_EQ(decoded.controller.ofc().sensory_delay, 0.04);
  EXPECT_EQ(decoded.controller.ofc().delay_compensation, core::DelayCompensation::predictive);
  json encoded = point_to_json(core::PointSpec{});
  encoded["motor_delay"] = 2.5;
  EXPECT_THROW(point_from_json(encoded), SpecInvalid);
}

}  // namespace
}  // namespace bikeofc::spec

namespace bikeofc::spec {
namespace {

// experiment_spec.hpp promises a bit-exact round trip of any valid point: initial_lean, once
// dropped by the point JSON, is a registry parameter like the others.
TEST(PointJson, InitialLeanRoundTripsAndIsASweepableParameter) {
  core::PointSpec point;
  point.trial.initial_lean = 0.1 + 0.2;
  EXPECT_EQ(bits(point_from_json(point_to_json(point)).trial.initial_lean), bits(0.1 + 0.2));
  const ExperimentSpec swept = parse_experiment(nlohmann::json::parse(
      R"({"name": "x", "model": "sdp", "trials": 1, "sweep": {"initial_lean": {"linspace": [-0.5, 0.5, 3]}}})"));
  EXPECT_EQ(swept.point(0).point.trial.initial_lean, -0.5);
  EXPECT_EQ(swept.point(2).point.trial.initial_lean, 0.5);
  try {
    parse_experiment(nlohmann::json::parse(
        R"({"name": "x", "model": "sdp", "trials": 1, "parameters": {"initial_lean": 0.6}})"));
    FAIL() << "initial_lean = 0.6 accepted";
  } catch (const SpecInvalid& invalid) {
    ASSERT_EQ(invalid.errors().size(), 1u) << invalid.what();
    EXPECT_EQ(invalid.errors()[0].pointer, "/parameters/initial_lean");
    EXPECT_EQ(invalid.errors()[0].message, "initial_lean = 0.6: must be in [-0.5, 0.5]");
  }
}

}  // namespace
}  // namespace bikeofc::spec
